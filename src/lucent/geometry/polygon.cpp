// SPDX-License-Identifier: MIT
// Polygon plane construction, the crossing test, and ear-clipping triangulation.
#include "lucent/geometry/polygon.h"

#include <cmath>
#include <utility>

namespace lucent {

// Newell's method: the area-weighted normal of the outline, exact for planar polygons.
static Vector3f newell_normal(const Point3f* v, uint32_t n) {
    Vector3f sum;
    for (uint32_t i = 0; i < n; ++i) {
        const Point3f& a = v[i];
        const Point3f& b = v[(i + 1) % n];
        sum.x += (a.y - b.y) * (a.z + b.z);
        sum.y += (a.z - b.z) * (a.x + b.x);
        sum.z += (a.x - b.x) * (a.y + b.y);
    }
    return sum;
}

bool make_polygon(const std::vector<Point3f>& vertices, uint32_t first, uint32_t count,
                  int material, Polygon* polygon) {
    if (count < 3) return false;
    Vector3f n = newell_normal(vertices.data() + first, count);
    float len = length(n);
    if (!(len > 0) || !std::isfinite(len)) return false;
    n = n / len;
    polygon->first = first;
    polygon->count = count;
    polygon->normal = Normal3f(n);
    // Average offset over all vertices, so that slightly non-planar input is split evenly.
    double d = 0;
    for (uint32_t i = 0; i < count; ++i) d -= dot(n, to_vector(vertices[first + i]));
    polygon->d = static_cast<float>(d / count);
    float ax = std::fabs(n.x), ay = std::fabs(n.y), az = std::fabs(n.z);
    polygon->drop_axis = (ax > ay && ax > az) ? 0 : (ay > az ? 1 : 2);
    polygon->material = material;
    return true;
}

// Inlined into contains, which the packets call for every lane whose plane is hit.
static inline __attribute__((always_inline)) bool crossings(const Polygon& polygon,
                                                           const Point3f* vertices, float u,
                                                           float v) {
    int iu = (polygon.drop_axis + 1) % 3;
    int iv = (polygon.drop_axis + 2) % 3;
    const Point3f* vert = vertices + polygon.first;
    bool inside = false;
    uint32_t n = polygon.count;
    for (uint32_t i = 0, j = n - 1; i < n; j = i++) {
        float ui = vert[i][iu], vi = vert[i][iv];
        float uj = vert[j][iu], vj = vert[j][iv];
        // The edge straddles the horizontal line through the point (half-open in v) ...
        if ((vi > v) != (vj > v)) {
            // ... and crosses it to the right of the point. The crossing is computed from the
            // lower end, so that the two polygons sharing this edge (walking it in opposite
            // directions) round it identically: no cracks, no double claims.
            if (vi > vj) {
                std::swap(ui, uj);
                std::swap(vi, vj);
            }
            float cross_u = ui + (v - vi) * (uj - ui) / (vj - vi);
            if (u < cross_u) inside = !inside;
        }
    }
    return inside;
}

bool contains_2d(const Polygon& polygon, const Point3f* vertices, float u, float v) {
    return crossings(polygon, vertices, u, v);
}

bool contains_angle_sum(const Polygon& polygon, const Point3f* vertices, float u, float v) {
    int iu = (polygon.drop_axis + 1) % 3;
    int iv = (polygon.drop_axis + 2) % 3;
    const Point3f* vert = vertices + polygon.first;
    uint32_t n = polygon.count;
    // Dropping an axis is an affine map of the plane: it may mirror the outline, which flips
    // the sum's sign, but never changes its magnitude, so |sum| decides.
    float sum = 0;
    for (uint32_t i = 0, j = n - 1; i < n; j = i++) {
        float ax = vert[j][iu] - u, ay = vert[j][iv] - v;
        float bx = vert[i][iu] - u, by = vert[i][iv] - v;
        sum += std::atan2(ax * by - ay * bx, ax * bx + ay * by);
    }
    return std::fabs(sum) > kPi;
}

const char* polygon_test_name(PolygonTest test) {
    return test == PolygonTest::AngleSum ? "angle_sum" : "crossings";
}

bool parse_polygon_test(const std::string& name, PolygonTest* test) {
    if (name == "crossings") *test = PolygonTest::Crossings;
    else if (name == "angle_sum") *test = PolygonTest::AngleSum;
    else return false;
    return true;
}

bool intersect(const Polygon& polygon, const Point3f* vertices, const Ray& ray, float t_max,
               float* t) {
    float denom = dot(polygon.normal, ray.d);
    if (denom == 0) return false;
    float th = -(dot(polygon.normal, to_vector(ray.o)) + polygon.d) / denom;
    if (!(th > ray.t_min && th < t_max)) return false;
    if (!contains(polygon, vertices, ray.at(th))) return false;
    *t = th;
    return true;
}

bool contains(const Polygon& polygon, const Point3f* vertices, const Point3f& p) {
    int iu = (polygon.drop_axis + 1) % 3;
    int iv = (polygon.drop_axis + 2) % 3;
    return polygon.test == PolygonTest::AngleSum
               ? contains_angle_sum(polygon, vertices, p[iu], p[iv])
               : crossings(polygon, vertices, p[iu], p[iv]);
}

void surface(const Polygon& polygon, const Point3f* vertices, const Ray& ray, float t,
             SurfaceHit* hit) {
    Point3f p = ray.at(t);
    float off = dot(polygon.normal, to_vector(p)) + polygon.d;
    hit->p = p - to_vector(polygon.normal) * off;
    hit->ng = polygon.normal;
    hit->ns = polygon.normal;
    hit->t = t;
    hit->p_error = point_error(max_abs(hit->p) + max_abs(vertices[polygon.first]));
    hit->material = polygon.material;
}

// Twice the signed area of triangle (a, b, c) projected along the normal.
static float signed_area(const Point3f& a, const Point3f& b, const Point3f& c, const Vector3f& n) {
    return dot(cross(b - a, c - a), n);
}

static bool in_triangle(const Point3f& p, const Point3f& a, const Point3f& b, const Point3f& c,
                        const Vector3f& n) {
    return signed_area(a, b, p, n) >= 0 && signed_area(b, c, p, n) >= 0 &&
           signed_area(c, a, p, n) >= 0;
}

std::vector<std::array<uint32_t, 3>> triangulate(const std::vector<Point3f>& points,
                                                 const Normal3f& normal) {
    std::vector<std::array<uint32_t, 3>> triangles;
    std::vector<uint32_t> ring(points.size());
    for (uint32_t i = 0; i < ring.size(); ++i) ring[i] = i;
    Vector3f n = to_vector(normal);
    // Ear clipping: O(n^2) per polygon, fine for the outlines scene files contain.
    size_t guard = 0;
    while (ring.size() > 3 && guard < 4 * points.size() * points.size()) {
        size_t m = ring.size();
        bool clipped = false;
        for (size_t i = 0; i < m; ++i) {
            uint32_t ia = ring[(i + m - 1) % m], ib = ring[i], ic = ring[(i + 1) % m];
            const Point3f &a = points[ia], &b = points[ib], &c = points[ic];
            if (signed_area(a, b, c, n) <= 0) continue;  // reflex or flat corner: not an ear
            bool empty = true;
            for (size_t k = 0; k < m && empty; ++k) {
                uint32_t ik = ring[k];
                if (ik == ia || ik == ib || ik == ic) continue;
                if (in_triangle(points[ik], a, b, c, n)) empty = false;
            }
            if (!empty) continue;
            triangles.push_back({ia, ib, ic});
            ring.erase(ring.begin() + static_cast<long>(i));
            clipped = true;
            break;
        }
        if (!clipped) break;  // degenerate outline: fall back to a fan of what is left
        ++guard;
    }
    for (size_t i = 1; i + 1 < ring.size(); ++i) triangles.push_back({ring[0], ring[i], ring[i + 1]});
    return triangles;
}

}  // namespace lucent
