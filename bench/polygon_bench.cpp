// SPDX-License-Identifier: MIT
// lucent-polygon-bench: the crossing test against the lecture's angle sum on the same points, for
// convex, concave and star outlines of growing vertex count. Single-threaded, medians of runs.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "lucent/app/json.h"
#include "lucent/geometry/polygon.h"
#include "lucent/io/file_io.h"
#include "bench_timing.h"

using namespace lucent;

namespace {

using bench::Clock;
using bench::median;
using bench::seconds;

struct Outline {
    std::string name;
    std::vector<Point3f> points;  // in the z = 0 plane
};

// n points on a circle (convex), or alternating between two radii (a star, concave).
Outline circle(int n, float inner) {
    Outline o{inner == 1 ? fmt::format("convex {}-gon", n) : fmt::format("star, {} vertices", n),
              {}};
    for (int i = 0; i < n; ++i) {
        float angle = 2 * kPi * i / n;
        float r = (i % 2 && inner != 1) ? inner : 1;
        o.points.emplace_back(r * std::cos(angle), r * std::sin(angle), 0);
    }
    return o;
}

// A comb of `teeth` teeth in [-1, 1]^2: concave and not star-shaped, 4 * teeth vertices.
Outline comb(int teeth) {
    Outline o{fmt::format("comb, {} vertices", 4 * teeth), {}};
    float w = 2.0f / (2 * teeth - 1);
    o.points.emplace_back(-1, -1, 0);
    o.points.emplace_back(1, -1, 0);
    for (int t = teeth - 1; t >= 0; --t) {
        float x1 = -1 + 2 * t * w, x0 = x1 + w;
        o.points.emplace_back(x0, 1, 0);
        o.points.emplace_back(x1, 1, 0);
        if (t > 0) {
            o.points.emplace_back(x1, -0.5f, 0);
            o.points.emplace_back(x1 - w, -0.5f, 0);
        }
    }
    return o;
}

template <typename Test>
double time_test(Test test, const std::vector<float>& uv, size_t* inside) {
    auto t0 = Clock::now();
    size_t n = 0;
    for (size_t i = 0; i + 1 < uv.size(); i += 2) n += test(uv[i], uv[i + 1]);
    double s = seconds(t0);
    *inside = n;
    return s;
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"lucent-polygon-bench: crossings against angle sums, ns per point test"};
    int points = 1 << 20, runs = 5;
    std::string json_path;
    app.add_option("--points", points, "Random points per outline")->check(CLI::Range(1000, 1 << 26));
    app.add_option("--runs", runs, "Runs per figure; the median is reported")->check(CLI::Range(1, 100));
    app.add_option("--json", json_path, "Write the figures as JSON");
    CLI11_PARSE(app, argc, argv);

    std::vector<Outline> outlines = {circle(4, 1),      circle(8, 1),  circle(32, 1),
                                     circle(10, 0.4f),  circle(40, 0.4f), comb(3),
                                     comb(10)};
    std::mt19937 rng(1);
    std::uniform_real_distribution<float> coord(-1.2f, 1.2f);
    std::vector<float> uv(2 * size_t(points));
    for (float& x : uv) x = coord(rng);

    std::printf("lucent-polygon-bench: %d random points in [-1.2, 1.2]^2 per outline, 1 thread, "
                "median of %d runs\n",
                points, runs);
    std::printf("%-20s %12s %12s %8s %12s\n", "outline", "crossings ns", "angle sum ns", "ratio",
                "disagree");
    Json json = Json::array();
    for (const Outline& o : outlines) {
        Polygon polygon;
        if (!make_polygon(o.points, 0, uint32_t(o.points.size()), 0, &polygon)) return 1;
        std::vector<double> tc, ta;
        size_t in_c = 0, in_a = 0;
        for (int r = 0; r < runs; ++r) {
            tc.push_back(time_test(
                [&](float u, float v) { return contains_2d(polygon, o.points.data(), u, v); }, uv,
                &in_c));
            ta.push_back(time_test(
                [&](float u, float v) {
                    return contains_angle_sum(polygon, o.points.data(), u, v);
                },
                uv, &in_a));
        }
        // Points on which the two disagree (on or within float rounding of an edge).
        size_t disagree = 0;
        for (size_t i = 0; i + 1 < uv.size(); i += 2)
            disagree += contains_2d(polygon, o.points.data(), uv[i], uv[i + 1]) !=
                        contains_angle_sum(polygon, o.points.data(), uv[i], uv[i + 1]);
        double nc = median(tc) / points * 1e9, na = median(ta) / points * 1e9;
        std::printf("%-20s %12.2f %12.2f %7.1fx %12zu\n", o.name.c_str(), nc, na, na / nc,
                    disagree);
        json.push_back({{"outline", o.name},
                        {"vertices", o.points.size()},
                        {"crossings_ns", json_rounded(nc, 3)},
                        {"angle_sum_ns", json_rounded(na, 3)},
                        {"inside", in_c},
                        {"disagree", disagree}});
    }
    if (!json_path.empty()) {
        try {
            write_file_atomically(json_path, json_text(json));
        } catch (const std::exception& e) {
            std::fprintf(stderr, "lucent-polygon-bench: error: %s\n", e.what());
            return 1;
        }
    }
    return 0;
}
