// SPDX-License-Identifier: MIT
// Ray/polygon intersection: the plane of the polygon, then an even-odd crossing test in 2D.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "lucent/core/ray.h"
#include "lucent/geometry/primitive.h"

namespace lucent {

/// How a polygon decides whether the plane's hit point lies inside its outline: the even-odd
/// crossing test (the default, what renderers use) or the lecture's sum of the angles subtended
/// at the point by the edges (2 pi inside, 0 outside), kept for teaching and for comparison.
enum class PolygonTest : uint8_t { Crossings, AngleSum };

/// A planar polygon of any vertex count, convex or concave, whose vertices live in a shared array.
struct Polygon {
    uint32_t first = 0;  ///< Index of the first vertex in the shared vertex array.
    uint32_t count = 0;
    Normal3f normal;     ///< Unit normal from the counter-clockwise order of the first vertices.
    float d = 0;         ///< Plane offset: dot(normal, p) + d = 0.
    uint8_t drop_axis = 2;  ///< The axis of largest normal component, dropped for the 2D test.
    PolygonTest test = PolygonTest::Crossings;  ///< Fits in drop_axis's padding.
    int material = 0;
};

/// Builds a polygon over vertices[first, first + count): computes the plane from Newell's method
/// (robust for concave and nearly degenerate outlines). Returns false if the area is zero.
bool make_polygon(const std::vector<Point3f>& vertices, uint32_t first, uint32_t count,
                  int material, Polygon* polygon);

/// Even-odd (crossing number) test of point (u, v) against the outline in the plane that drops
/// polygon.drop_axis. Points exactly on an edge follow a half-open rule, so that two polygons
/// sharing an edge never both claim (or both miss) it.
bool contains_2d(const Polygon& polygon, const Point3f* vertices, float u, float v);

/// The angle-sum test of point (u, v) in the same plane: the signed angles from each vertex to
/// the next, seen from the point, add up to 2 pi times the winding number. Inside when the sum
/// is nearer 2 pi than 0, so a self-overlapping outline counts its doubly wound parts as inside
/// (crossings calls them outside). Points on an edge are undefined: the sum jumps there.
bool contains_angle_sum(const Polygon& polygon, const Point3f* vertices, float u, float v);

/// Whether p, a point of the polygon's plane, lies inside its outline by the polygon's own test
/// (in the plane that drops polygon.drop_axis): the second half of intersect, which the SIMD
/// packets (Polygon4) call for the lanes whose plane the ray meets.
bool contains(const Polygon& polygon, const Point3f* vertices, const Point3f& p);

/// The name of a test in scene files and on the command line ("crossings", "angle_sum"); and
/// the test of a name, false if it is none.
const char* polygon_test_name(PolygonTest test);
bool parse_polygon_test(const std::string& name, PolygonTest* test);

/// t of the hit within (ray.t_min, t_max) inside the outline; false if none.
bool intersect(const Polygon& polygon, const Point3f* vertices, const Ray& ray, float t_max,
               float* t);

void surface(const Polygon& polygon, const Point3f* vertices, const Ray& ray, float t,
             SurfaceHit* hit);

/// Splits a simple planar polygon (convex or concave) into triangles by ear clipping; returns
/// index triples into points. Used for patches, whose normals are interpolated per triangle.
std::vector<std::array<uint32_t, 3>> triangulate(const std::vector<Point3f>& points,
                                                 const Normal3f& normal);

}  // namespace lucent
