// SPDX-License-Identifier: MIT
// lucent-obj-bench: reading an OBJ file into a mesh, Lucent's reader against tinyobjloader's
// LoadObj on the same file, in alternation, medians of runs. With --copies, the file is that many
// copies of the input mesh side by side (distinct vertices), written to a temporary file first.
#include <malloc.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <tiny_obj_loader.h>

#include "lucent/app/commands.h"
#include "lucent/app/json.h"
#include "lucent/core/error.h"
#include "lucent/io/file_io.h"
#include "lucent/io/mesh_reader.h"
#include "bench_timing.h"

using namespace lucent;

namespace {

using bench::Clock;
using bench::median;
using bench::seconds;

template <typename F>
double timed(F&& f) {
    auto t0 = Clock::now();
    f();
    return seconds(t0);
}

// The mesh's triangles `copies` times, each copy shifted along x by its box's width: an OBJ of
// positions and faces only, as large scanned meshes are.
std::string copies_obj(const TriangleMesh& mesh, int copies) {
    Bounds3f b = mesh.bounds();
    float step = 1.1f * (b.max.x - b.min.x);
    std::string out;
    out.reserve(size_t(copies) * (mesh.positions.size() * 30 + mesh.indices.size() * 8));
    for (int c = 0; c < copies; ++c)
        for (const Point3f& p : mesh.positions)
            out += fmt::format("v {:.6f} {:.6f} {:.6f}\n", p.x + c * step, p.y, p.z);
    for (int c = 0; c < copies; ++c) {
        size_t base = size_t(c) * mesh.positions.size() + 1;
        for (size_t i = 0; i + 2 < mesh.indices.size(); i += 3)
            out += fmt::format("f {} {} {}\n", base + mesh.indices[i], base + mesh.indices[i + 1],
                               base + mesh.indices[i + 2]);
    }
    return out;
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"lucent-obj-bench: Lucent's OBJ reader against tinyobjloader's LoadObj"};
    std::string input, json_path;
    int runs = 5, copies = 1;
    app.add_option("mesh", input, "An OBJ file")->required();
    app.add_option("--copies", copies, "Read a file of this many copies of the mesh")
        ->check(CLI::Range(1, 1000));
    app.add_option("--runs", runs, "Runs of each reader; the median is reported")
        ->check(CLI::Range(1, 100));
    app.add_option("--json", json_path, "Write the figures as JSON");
    CLI11_PARSE(app, argc, argv);
    // Large blocks always mapped afresh, as in a new process: glibc would otherwise raise its
    // threshold after the first run, and later runs would reuse memory already faulted in.
    mallopt(M_MMAP_THRESHOLD, 128 * 1024);

    try {
        namespace fs = std::filesystem;
        std::string path = input;
        // The file of copies, removed however the benchmark ends.
        struct Temporary {
            fs::path path;
            ~Temporary() {
                std::error_code ec;
                if (!path.empty()) fs::remove(path, ec);
            }
        } temporary;
        if (copies > 1) {
            temporary.path = fs::temp_directory_path() /
                        fmt::format("lucent-obj-bench-{}.obj", static_cast<long>(::getpid()));
            write_file_atomically(temporary.path.string(), copies_obj(read_mesh(input), copies));
            path = temporary.path.string();
        }
        std::vector<double> lucent_s, tinyobj_s;
        size_t triangles = 0, tinyobj_corners = 0;
        for (int r = 0; r < runs; ++r) {
            lucent_s.push_back(timed([&] { triangles = read_mesh(path).triangle_count(); }));
            tinyobj_s.push_back(timed([&] {
                // The library alone: its own parse into its arrays, nothing checked or shared.
                tinyobj::attrib_t attrib;
                std::vector<tinyobj::shape_t> shapes;
                std::vector<tinyobj::material_t> materials;
                std::string warn, err;
                if (!tinyobj::LoadObj(&attrib, &shapes, &materials, &warn, &err, path.c_str()))
                    throw std::runtime_error("tinyobjloader: " + err);
                tinyobj_corners = 0;
                for (const tinyobj::shape_t& s : shapes) tinyobj_corners += s.mesh.indices.size();
            }));
        }
        const double megabytes = double(fs::file_size(path)) / (1 << 20);
        if (tinyobj_corners != 3 * triangles)
            throw std::runtime_error(fmt::format("tinyobjloader read {} corners, Lucent {}",
                                                 tinyobj_corners, 3 * triangles));
        const double l = median(lucent_s), t = median(tinyobj_s);
        std::printf("lucent-obj-bench %s: %d cop%s, %zu triangles, %.1f MiB, median of %d runs\n",
                    input.c_str(), copies, copies == 1 ? "y" : "ies", triangles, megabytes, runs);
        std::printf("%-28s %10s %14s\n", "reader", "seconds", "M triangles/s");
        std::printf("%-28s %10.3f %14.2f\n", "Lucent (checked, shared)", l, triangles / l * 1e-6);
        std::printf("%-28s %10.3f %14.2f\n", "tinyobjloader LoadObj", t, triangles / t * 1e-6);
        std::printf("(LoadObj / Lucent: %.2fx; LoadObj only parses: no checks, no shared "
                    "vertices)\n",
                    t / l);
        if (!json_path.empty())
            write_file_atomically(json_path, json_text({{"mesh", input},
                                                        {"copies", copies},
                                                        {"triangles", triangles},
                                                        {"mib", json_rounded(megabytes, 2)},
                                                        {"lucent_s", json_rounded(l, 4)},
                                                        {"tinyobj_loadobj_s", json_rounded(t, 4)}}));
    } catch (const Error& e) {
        std::fprintf(stderr, "%s: error: %s\n", e.loc().to_string().c_str(), e.message().c_str());
        return 1;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "lucent-obj-bench: error: %s\n", e.what());
        return 1;
    }
    return 0;
}
