// SPDX-License-Identifier: MIT
// Unit tests of polygons: plane construction, the crossing test, shared edges and ear clipping.
#include "lucent/geometry/polygon.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace lucent {
namespace {

struct Point2 {
    double u, v;
};

Ray make_ray(Point3f o, Vector3f d) { return Ray{o, normalize(d)}; }

std::vector<Point3f> in_z_plane(const std::vector<Point2>& outline, float z = 0) {
    std::vector<Point3f> points;
    for (const Point2& p : outline) points.emplace_back(float(p.u), float(p.v), z);
    return points;
}

// "L": the unit squares [0,2]x[0,1] and [0,1]x[1,2]; the notch is [1,2]x[1,2].
const std::vector<Point2> kL = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};

// Five-pointed star, counter-clockwise, tips at radius 1 and inner corners at radius 0.4.
std::vector<Point2> star() {
    std::vector<Point2> points;
    for (int i = 0; i < 10; ++i) {
        double angle = kPi / 2 + i * kPi / 5;
        double r = i % 2 == 0 ? 1.0 : 0.4;
        points.push_back({r * std::cos(angle), r * std::sin(angle)});
    }
    return points;
}

// Concave 12-vertex outline with slanted edges: alternating radii around the origin.
std::vector<Point2> spiky12() {
    const double radii[12] = {1.0, 0.4, 0.9, 0.3, 1.1, 0.5, 0.8, 0.2, 1.0, 0.6, 0.7, 0.35};
    std::vector<Point2> points;
    for (int i = 0; i < 12; ++i) {
        double angle = 2 * kPi * i / 12 + 0.1;
        points.push_back({radii[i] * std::cos(angle), radii[i] * std::sin(angle)});
    }
    return points;
}

// Concave 12-vertex comb with three teeth; not star-shaped about any point.
const std::vector<Point2> kComb = {{0, 0}, {5, 0}, {5, 3}, {4, 3}, {4, 1}, {3, 1},
                                   {3, 3}, {2, 3}, {2, 1}, {1, 1}, {1, 3}, {0, 3}};

// Reference: sum of angles subtended by the edges is 2*pi inside, 0 outside. Each edge (a, b)
// contributes the signed angle from a - p to b - p; the sum is 2*pi times the winding number,
// which for a simple polygon is +-1 inside and 0 outside.
bool winding_angle_inside(const std::vector<Point2>& outline, Point2 p) {
    double sum = 0;
    size_t n = outline.size();
    for (size_t i = 0; i < n; ++i) {
        Point2 a = outline[i], b = outline[(i + 1) % n];
        double ax = a.u - p.u, ay = a.v - p.v, bx = b.u - p.u, by = b.v - p.v;
        sum += std::atan2(ax * by - ay * bx, ax * bx + ay * by);
    }
    return std::fabs(sum) > kPi;  // 2*pi versus 0, with a wide margin
}

double distance_to_segment(Point2 p, Point2 a, Point2 b) {
    double ex = b.u - a.u, ey = b.v - a.v;
    double s = ((p.u - a.u) * ex + (p.v - a.v) * ey) / (ex * ex + ey * ey);
    s = std::clamp(s, 0.0, 1.0);
    double dx = a.u + s * ex - p.u, dy = a.v + s * ey - p.v;
    return std::sqrt(dx * dx + dy * dy);
}

double distance_to_outline(const std::vector<Point2>& outline, Point2 p) {
    double d = kInfinity;
    for (size_t i = 0; i < outline.size(); ++i)
        d = std::min(d, distance_to_segment(p, outline[i], outline[(i + 1) % outline.size()]));
    return d;
}

// Twice the signed area by the shoelace formula.
double shoelace2(const std::vector<Point2>& outline) {
    double sum = 0;
    for (size_t i = 0; i < outline.size(); ++i) {
        const Point2 &a = outline[i], &b = outline[(i + 1) % outline.size()];
        sum += a.u * b.v - b.u * a.v;
    }
    return sum;
}

Polygon build(const std::vector<Point3f>& vertices, uint32_t first, uint32_t count) {
    Polygon polygon;
    EXPECT_TRUE(make_polygon(vertices, first, count, 0, &polygon));
    return polygon;
}

}  // namespace

TEST(Polygon, MakePolygonOnSquare) {
    // Two unrelated points first, so that `first` matters.
    std::vector<Point3f> vertices = {{9, 9, 9}, {8, 8, 8}};
    for (const Point3f& p : in_z_plane({{0, 0}, {2, 0}, {2, 2}, {0, 2}}, 1.5f))
        vertices.push_back(p);
    Polygon square;
    ASSERT_TRUE(make_polygon(vertices, 2, 4, 4, &square));
    EXPECT_EQ(square.first, 2u);
    EXPECT_EQ(square.count, 4u);
    EXPECT_EQ(square.material, 4);
    EXPECT_FLOAT_EQ(square.normal.x, 0);
    EXPECT_FLOAT_EQ(square.normal.y, 0);
    EXPECT_FLOAT_EQ(square.normal.z, 1) << "counter-clockwise seen from +z";
    EXPECT_FLOAT_EQ(square.d, -1.5f);
    EXPECT_EQ(square.drop_axis, 2);

    float t = 0;
    ASSERT_TRUE(intersect(square, vertices.data(), make_ray({1, 1, 5}, {0, 0, -1}), kInfinity, &t));
    EXPECT_FLOAT_EQ(t, 3.5f);
    EXPECT_FALSE(
        intersect(square, vertices.data(), make_ray({3, 1, 5}, {0, 0, -1}), kInfinity, &t));
    EXPECT_FALSE(intersect(square, vertices.data(), make_ray({1, 1, 5}, {0, 0, 1}), kInfinity, &t))
        << "square behind the ray";
    EXPECT_FALSE(intersect(square, vertices.data(), make_ray({1, 1, 5}, {0, 0, -1}), 3.0f, &t))
        << "beyond t_max";
}

TEST(Polygon, ClockwiseOrderFlipsTheNormal) {
    std::vector<Point3f> vertices = in_z_plane({{0, 0}, {0, 2}, {2, 2}, {2, 0}});
    Polygon square = build(vertices, 0, 4);
    EXPECT_FLOAT_EQ(square.normal.z, -1);
    float t;
    EXPECT_TRUE(intersect(square, vertices.data(), make_ray({1, 1, 5}, {0, 0, -1}), kInfinity, &t));
}

TEST(Polygon, ConcaveLMissesInTheNotch) {
    std::vector<Point3f> vertices = in_z_plane(kL);
    Polygon l = build(vertices, 0, uint32_t(kL.size()));
    EXPECT_FLOAT_EQ(l.normal.z, 1);
    struct Case {
        float u, v;
        bool inside;
    };
    const Case cases[] = {{0.5f, 0.5f, true},   {1.5f, 0.5f, true},  {0.5f, 1.5f, true},
                          {1.5f, 1.5f, false},  {1.9f, 1.9f, false}, {1.1f, 1.1f, false},
                          {0.9f, 1.9f, true},   {1.9f, 0.9f, true},  {2.5f, 0.5f, false},
                          {-0.1f, 1.0f, false}, {0.5f, 2.5f, false}};
    for (const Case& c : cases) {
        EXPECT_EQ(contains_2d(l, vertices.data(), c.u, c.v), c.inside) << c.u << ", " << c.v;
        float t = 0;
        bool hit =
            intersect(l, vertices.data(), make_ray({c.u, c.v, 2}, {0, 0, -1}), kInfinity, &t);
        EXPECT_EQ(hit, c.inside) << c.u << ", " << c.v;
        if (hit) {
            EXPECT_FLOAT_EQ(t, 2);
        }
    }
}

TEST(Polygon, TiltedStarDropsDominantAxis) {
    // The star in the plane spanned by u = (0, 1, 0) and v ~ (0.3, 0, 1): normal ~ (1, 0, -0.3).
    const Vector3f u(0, 1, 0), v = normalize(Vector3f(0.3f, 0, 1));
    const Point3f origin(4, -1, 2);
    std::vector<Point2> outline = star();
    std::vector<Point3f> vertices;
    for (const Point2& p : outline) vertices.push_back(origin + u * float(p.u) + v * float(p.v));
    Polygon polygon = build(vertices, 0, uint32_t(vertices.size()));
    Vector3f expected = normalize(cross(u, v));
    EXPECT_NEAR(polygon.normal.x, expected.x, 1e-5f);
    EXPECT_NEAR(polygon.normal.y, expected.y, 1e-5f);
    EXPECT_NEAR(polygon.normal.z, expected.z, 1e-5f);
    EXPECT_EQ(polygon.drop_axis, 0);
    EXPECT_NEAR(dot(polygon.normal, to_vector(origin)) + polygon.d, 0, 1e-5f);

    std::mt19937 rng(12111);
    std::uniform_real_distribution<double> coord(-1.2, 1.2);
    int inside = 0, outside = 0;
    for (int i = 0; i < 2000; ++i) {
        Point2 p{coord(rng), coord(rng)};
        if (distance_to_outline(outline, p) < 1e-3) continue;
        Point3f target = origin + u * float(p.u) + v * float(p.v);
        Point3f eye = target + expected * 5 + u * 0.5f;  // slightly oblique
        Ray ray = make_ray(eye, target - eye);
        float t = 0;
        bool expect_inside = winding_angle_inside(outline, p);
        ASSERT_EQ(intersect(polygon, vertices.data(), ray, kInfinity, &t), expect_inside)
            << p.u << ", " << p.v;
        (expect_inside ? inside : outside)++;
        if (expect_inside) {
            SurfaceHit hit;
            surface(polygon, vertices.data(), ray, t, &hit);
            EXPECT_NEAR(distance(hit.p, target), 0, 1e-4f);
            EXPECT_NEAR(dot(hit.ng, to_vector(hit.p)) + polygon.d, 0, 1e-5f);
        }
    }
    EXPECT_GT(inside, 200);
    EXPECT_GT(outside, 200);
    // The centre is inside, the gap between two tips is not.
    EXPECT_TRUE(contains_2d(polygon, vertices.data(), origin.y, origin.z));
}

TEST(Polygon, ContainsMatchesWindingAngleOracle) {
    std::mt19937 rng(12111);
    for (const std::vector<Point2>& outline : {spiky12(), kComb}) {
        std::vector<Point3f> vertices = in_z_plane(outline);
        Polygon polygon = build(vertices, 0, uint32_t(outline.size()));
        ASSERT_EQ(polygon.drop_axis, 2);
        double min_u = kInfinity, max_u = -kInfinity, min_v = kInfinity, max_v = -kInfinity;
        for (const Point2& p : outline) {
            min_u = std::min(min_u, p.u), max_u = std::max(max_u, p.u);
            min_v = std::min(min_v, p.v), max_v = std::max(max_v, p.v);
        }
        std::uniform_real_distribution<float> uu(float(min_u) - 0.2f, float(max_u) + 0.2f);
        std::uniform_real_distribution<float> vv(float(min_v) - 0.2f, float(max_v) + 0.2f);
        int inside = 0, tested = 0;
        for (int i = 0; i < 5000; ++i) {
            float u = uu(rng), v = vv(rng);
            if (distance_to_outline(outline, {u, v}) < 1e-4) continue;
            bool expected = winding_angle_inside(outline, {u, v});
            ASSERT_EQ(contains_2d(polygon, vertices.data(), u, v), expected) << u << ", " << v;
            inside += expected;
            ++tested;
        }
        EXPECT_GT(tested, 4500);
        EXPECT_GT(inside, tested / 10);
        EXPECT_LT(inside, tested * 9 / 10);
    }
}

TEST(Polygon, SharedEdgeOfTwoSquaresHitsExactlyOne) {
    // [0,1]x[0,1] and [1,2]x[0,1] share the edge x = 1 (one clockwise, to vary the traversal).
    std::vector<Point3f> vertices = in_z_plane({{0, 0}, {1, 0}, {1, 1}, {0, 1}});
    for (const Point3f& p : in_z_plane({{1, 0}, {1, 1}, {2, 1}, {2, 0}})) vertices.push_back(p);
    Polygon left = build(vertices, 0, 4), right = build(vertices, 4, 4);
    std::mt19937 rng(12111);
    std::uniform_real_distribution<float> along(0.001f, 0.999f), spread(-3, 3);
    for (int i = 0; i < 5000; ++i) {
        Point3f target(1, along(rng), 0);
        Point3f o(spread(rng), spread(rng), 2 + spread(rng) + 3.5f);
        Ray ray = make_ray(o, target - o);
        float t;
        int hits = intersect(left, vertices.data(), ray, kInfinity, &t) +
                   intersect(right, vertices.data(), ray, kInfinity, &t);
        ASSERT_EQ(hits, 1) << "ray towards (1, " << target.y << ", 0)";
        int claims = contains_2d(left, vertices.data(), 1, target.y) +
                     contains_2d(right, vertices.data(), 1, target.y);
        ASSERT_EQ(claims, 1) << "point (1, " << target.y << ")";
    }
}

TEST(Polygon, SharedHorizontalEdgeAndCornerClaimedOnce) {
    // Four unit squares around the corner (1, 1).
    std::vector<Point3f> vertices;
    for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 2; ++i)
            for (const Point3f& p : in_z_plane({{double(i), double(j)},
                                                {double(i + 1), double(j)},
                                                {double(i + 1), double(j + 1)},
                                                {double(i), double(j + 1)}}))
                vertices.push_back(p);
    std::vector<Polygon> squares;
    for (uint32_t k = 0; k < 4; ++k) squares.push_back(build(vertices, 4 * k, 4));
    auto claims = [&](float u, float v) {
        int n = 0;
        for (const Polygon& s : squares) n += contains_2d(s, vertices.data(), u, v);
        return n;
    };
    EXPECT_EQ(claims(1, 1), 1) << "the shared corner";
    EXPECT_EQ(claims(0.5f, 1), 1) << "shared horizontal edge";
    EXPECT_EQ(claims(1.5f, 1), 1) << "shared horizontal edge";
    EXPECT_EQ(claims(1, 0.5f), 1) << "shared vertical edge";
    EXPECT_EQ(claims(1, 1.5f), 1) << "shared vertical edge";
    EXPECT_EQ(claims(0.3f, 0.7f), 1);
    EXPECT_EQ(claims(2.5f, 0.7f), 0);
}

// Two polygons walk a shared slanted edge in opposite directions; the crossing must be rounded
// the same way for both, or some points on it are claimed by both and others by neither.
TEST(Polygon, SlantedSharedEdgeClaimedByExactlyOne) {
    std::vector<Point3f> vertices = in_z_plane({{-1, 0}, {0, 0}, {1, 3}, {-1, 3}});
    for (const Point3f& p : in_z_plane({{0, 0}, {2, 0}, {2, 3}, {1, 3}})) vertices.push_back(p);
    Polygon left = build(vertices, 0, 4), right = build(vertices, 4, 4);
    for (int k = 1; k < 3000; ++k) {
        float v = k / 1000.0f;
        float u = v / 3;
        for (float uu : {std::nextafter(u, -1.0f), u, std::nextafter(u, 2.0f)}) {
            int claims = contains_2d(left, vertices.data(), uu, v) +
                         contains_2d(right, vertices.data(), uu, v);
            ASSERT_EQ(claims, 1) << "point (" << uu << ", " << v << ")";
        }
    }
}

TEST(Polygon, TriangulateConcavePolygonsPreservesArea) {
    const Vector3f u = normalize(Vector3f(1, 1, 0)), v = normalize(Vector3f(-1, 1, 2));
    const Point3f origin(-2, 3, 1);
    const Vector3f n = normalize(cross(u, v));
    for (const std::vector<Point2>& outline : {kL, star(), spiky12(), kComb}) {
        // Embed in a tilted plane so that the normal matters.
        std::vector<Point3f> points;
        for (const Point2& p : outline) points.push_back(origin + u * float(p.u) + v * float(p.v));
        Polygon polygon = build(points, 0, uint32_t(points.size()));
        EXPECT_NEAR(dot(polygon.normal, n), 1, 1e-5f);
        auto triangles = triangulate(points, polygon.normal);
        ASSERT_EQ(triangles.size(), outline.size() - 2);
        double area = 0;
        for (const auto& tri : triangles) {
            for (uint32_t index : tri) ASSERT_LT(index, points.size());
            ASSERT_NE(tri[0], tri[1]);
            ASSERT_NE(tri[1], tri[2]);
            ASSERT_NE(tri[0], tri[2]);
            const Point3f &a = points[tri[0]], &b = points[tri[1]], &c = points[tri[2]];
            double twice = dot(cross(b - a, c - a), polygon.normal);
            EXPECT_GT(twice, 0) << "triangle oriented along the normal";
            area += twice / 2;
            // The triangle lies inside the outline: its centroid does.
            Point2 centroid{(outline[tri[0]].u + outline[tri[1]].u + outline[tri[2]].u) / 3,
                            (outline[tri[0]].v + outline[tri[1]].v + outline[tri[2]].v) / 3};
            EXPECT_TRUE(winding_angle_inside(outline, centroid));
        }
        double expected = shoelace2(outline) / 2;
        EXPECT_GT(expected, 0);
        EXPECT_NEAR(area, expected, 1e-5 * expected) << outline.size() << " vertices";
    }
}

// The lecture's angle sum by hand: from the centre of the unit square each edge subtends 90
// degrees (4 x 90 = 360: inside); from (2, 0.5) the edges (0,0)-(1,0), (1,0)-(1,1), (1,1)-(0,1),
// (0,1)-(0,0) subtend +12.53, -53.13, +12.53 and +28.07 degrees: 0, outside.
TEST(Polygon, AngleSumHandWorkedCases) {
    std::vector<Point3f> square = in_z_plane({{0, 0}, {1, 0}, {1, 1}, {0, 1}});
    Polygon p = build(square, 0, 4);
    EXPECT_TRUE(contains_angle_sum(p, square.data(), 0.5f, 0.5f));
    EXPECT_TRUE(contains_angle_sum(p, square.data(), 0.9f, 0.1f));
    EXPECT_FALSE(contains_angle_sum(p, square.data(), 2, 0.5f));
    EXPECT_FALSE(contains_angle_sum(p, square.data(), -0.5f, -0.5f));
    std::vector<Point3f> l = in_z_plane(kL);
    Polygon pl = build(l, 0, uint32_t(kL.size()));
    EXPECT_TRUE(contains_angle_sum(pl, l.data(), 0.5f, 1.5f));
    EXPECT_FALSE(contains_angle_sum(pl, l.data(), 1.5f, 1.5f)) << "in the notch";
    // Clockwise order: the sum is -360 degrees, still inside.
    std::vector<Point3f> cw = in_z_plane({{0, 0}, {0, 1}, {1, 1}, {1, 0}});
    Polygon pcw = build(cw, 0, 4);
    EXPECT_TRUE(contains_angle_sum(pcw, cw.data(), 0.5f, 0.5f));
}

// A pentagram drawn as one self-crossing outline {5/2}: its centre is wound twice, so the angles
// sum to 720 degrees (inside for the angle sum) while a ray from it crosses two edges (outside
// for the even-odd rule). The points of the star, wound once, are inside for both.
TEST(Polygon, PentagramCentreIsWhereTheTestsDiffer) {
    std::vector<Point2> outline;
    for (int i = 0; i < 5; ++i) {
        double angle = kPi / 2 + i * 4 * kPi / 5;
        outline.push_back({std::cos(angle), std::sin(angle)});
    }
    std::vector<Point3f> vertices = in_z_plane(outline);
    Polygon p = build(vertices, 0, 5);
    EXPECT_TRUE(contains_angle_sum(p, vertices.data(), 0, 0));
    EXPECT_FALSE(contains_2d(p, vertices.data(), 0, 0));
    EXPECT_TRUE(contains_angle_sum(p, vertices.data(), 0, 0.8f)) << "the top point";
    EXPECT_TRUE(contains_2d(p, vertices.data(), 0, 0.8f)) << "the top point";
}

// Away from the edges (where the angle sum jumps and crossings follow a half-open rule) both
// tests agree, on convex, concave and star outlines, in a tilted plane, through intersect().
TEST(Polygon, AngleSumAgreesWithCrossingsAwayFromEdges) {
    std::vector<Point2> hexagon;
    for (int i = 0; i < 6; ++i)
        hexagon.push_back({1.5 * std::cos(i * kPi / 3), 1.5 * std::sin(i * kPi / 3)});
    const Vector3f u = normalize(Vector3f(1, 0.2f, 0)), v = normalize(Vector3f(0, 0.5f, 1));
    const Vector3f n = normalize(cross(u, v));
    const Point3f origin(1, 2, -3);
    std::mt19937 rng(17);
    for (const std::vector<Point2>& outline : {hexagon, kL, kComb, star(), spiky12()}) {
        std::vector<Point3f> vertices;
        for (const Point2& p : outline) vertices.push_back(origin + u * float(p.u) + v * float(p.v));
        Polygon crossings = build(vertices, 0, uint32_t(outline.size()));
        Polygon angles = crossings;
        angles.test = PolygonTest::AngleSum;
        double lo = kInfinity, hi = -kInfinity;
        for (const Point2& p : outline) lo = std::min({lo, p.u, p.v}), hi = std::max({hi, p.u, p.v});
        std::uniform_real_distribution<double> coord(lo - 0.3, hi + 0.3);
        int inside = 0, tested = 0;
        for (int i = 0; i < 4000; ++i) {
            Point2 p{coord(rng), coord(rng)};
            if (distance_to_outline(outline, p) < 1e-3) continue;
            Point3f target = origin + u * float(p.u) + v * float(p.v);
            Ray ray = make_ray(target + n * 4 + u * 0.3f, n * -4 - u * 0.3f);
            float t1 = 0, t2 = 0;
            bool a = intersect(crossings, vertices.data(), ray, kInfinity, &t1);
            bool b = intersect(angles, vertices.data(), ray, kInfinity, &t2);
            ASSERT_EQ(a, b) << outline.size() << " vertices, point " << p.u << ", " << p.v;
            ASSERT_EQ(a, winding_angle_inside(outline, p));
            if (a) {
                EXPECT_EQ(t1, t2);
            }
            inside += a;
            ++tested;
        }
        EXPECT_GT(inside, 100) << outline.size() << " vertices";
        EXPECT_LT(inside, tested - 100);
    }
}

TEST(Polygon, PolygonTestNames) {
    PolygonTest t = PolygonTest::Crossings;
    EXPECT_TRUE(parse_polygon_test("angle_sum", &t));
    EXPECT_EQ(t, PolygonTest::AngleSum);
    EXPECT_STREQ(polygon_test_name(t), "angle_sum");
    EXPECT_TRUE(parse_polygon_test("crossings", &t));
    EXPECT_EQ(t, PolygonTest::Crossings);
    EXPECT_FALSE(parse_polygon_test("winding", &t));
    EXPECT_EQ(sizeof(Polygon), 32u) << "the test fits in the padding";
}

TEST(Polygon, DegenerateOutlinesAreRejected) {
    Polygon polygon;
    std::vector<Point3f> collinear = {{0, 0, 0}, {1, 1, 1}, {2, 2, 2}, {3, 3, 3}};
    EXPECT_FALSE(make_polygon(collinear, 0, 4, 0, &polygon));
    std::vector<Point3f> repeated = {{1, 2, 3}, {1, 2, 3}, {1, 2, 3}};
    EXPECT_FALSE(make_polygon(repeated, 0, 3, 0, &polygon));
    std::vector<Point3f> two = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    EXPECT_FALSE(make_polygon(two, 0, 2, 0, &polygon)) << "fewer than three vertices";
    EXPECT_TRUE(make_polygon(two, 0, 3, 0, &polygon));
}

}  // namespace lucent
