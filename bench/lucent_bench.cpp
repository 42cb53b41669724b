// SPDX-License-Identifier: MIT
// lucent-bench: Lucent's BVH against Embree on the very same rays (camera, shadow, diffuse, a
// second diffuse bounce), single-threaded and on all cores, with BVH build time and memory.
// Medians of several runs. The diffuse rays are traced also sorted as a ray stream would
// trace them, to weigh streams against single rays for the path tracer's bounces.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "lucent/accel/bvh_accel.h"
#include "lucent/app/commands.h"
#include "lucent/app/json.h"
#include "lucent/core/error.h"
#include "lucent/core/frame.h"
#include "lucent/core/parallel.h"
#include "lucent/core/sampling.h"
#include "lucent/geometry/offset.h"
#include "lucent/io/file_io.h"
#include "lucent/io/mesh_reader.h"
#include "lucent/scene/build_scene.h"
#if defined(LUCENT_WITH_EMBREE)
#include "lucent/accel/embree_accel.h"
#endif
#include "bench_timing.h"

using namespace lucent;

namespace {

using bench::Clock;
using bench::median;
using bench::seconds;

struct Workload {
    ShapeSet shapes;
    Camera camera;
    Point3f light;
};

// A camera that frames the mesh's bounding sphere from the front-right and above.
Workload workload_from_mesh(const std::string& path, int copies, int size) {
    Workload w;
    TriangleMesh mesh = read_mesh(path);
    if (copies > 1) {
        // Copies side by side in a square grid: distinct triangles, no instancing.
        Bounds3f b = mesh.bounds();
        Vector3f step = b.diagonal() * 1.1f;
        int side = static_cast<int>(std::ceil(std::sqrt(double(copies))));
        TriangleMesh all;
        all.name = mesh.name;
        for (int c = 0; c < copies; ++c) {
            Vector3f offset(step.x * (c % side), 0, step.z * (c / side));
            auto base = static_cast<uint32_t>(all.positions.size());
            for (const Point3f& p : mesh.positions) all.positions.push_back(p + offset);
            for (uint32_t i : mesh.indices) all.indices.push_back(base + i);
        }
        mesh = std::move(all);
    }
    Bounds3f b = mesh.bounds();
    Point3f c = b.center();
    float r = 0.5f * length(b.diagonal());
    Vector3f view = normalize(Vector3f(0.4f, 0.35f, 1.0f));
    float fov = 40;
    float dist = r / std::sin(radians(fov) / 2) * 1.05f;
    Point3f eye = c + view * dist;
    w.camera = Camera(eye, c, Vector3f(0, 1, 0), fov, 0, size, size);
    w.light = c + Vector3f(-0.5f, 1.2f, 0.8f) * (2 * r);
    w.shapes.add_mesh(std::move(mesh));
    return w;
}

Workload workload_from_scene(const std::string& path, int size) {
    SceneDesc desc = load_scene(path, nullptr);
    desc.camera.width = desc.camera.height = size;
    std::unique_ptr<Scene> scene = build_scene(desc, AccelKind::Linear);
    Workload w;
    w.shapes = std::move(scene->shapes);
    w.camera = scene->camera;
    w.light = w.camera.eye();
    for (const Light& l : scene->lights)
        if (const auto* p = std::get_if<PointLight>(&l)) {
            w.light = p->position;
            break;
        }
    return w;
}

struct RaySets {
    std::vector<Ray> camera, shadow, diffuse, bounce2;
};

// A cosine-distributed ray from a hit, on the side the ray came from: the path tracer's own
// sampling routine, in the frame of the normal.
Ray diffuse_ray(const SurfaceHit& hit, const Vector3f& incoming, std::mt19937& rng) {
    std::uniform_real_distribution<float> u01(0, 1);
    const Frame frame = Frame::from_z(to_vector(face_forward(hit.ng, -incoming)));
    const float u = u01(rng), v = u01(rng);
    return spawn_ray(hit, normalize(frame.from_local(sample_cosine_hemisphere({u, v}))));
}

// Camera rays, then from every camera hit a shadow ray to the light and a cosine-weighted
// diffuse ray, and from every diffuse hit a second one (bounce2, in the order of the paths, as
// a path tracer that follows one path at a time traces them), made with Lucent's BVH once;
// both accelerators then trace the same arrays.
RaySets make_rays(const Workload& w, const Accel& accel) {
    RaySets sets;
    int width = w.camera.width(), height = w.camera.height();
    sets.camera.reserve(size_t(width) * height);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) sets.camera.push_back(w.camera.generate_ray(x + 0.5f, y + 0.5f));
    std::mt19937 rng(12111);
    for (const Ray& ray : sets.camera) {
        PrimHit ph;
        if (!accel.intersect(ray, &ph)) continue;
        SurfaceHit hit = w.shapes.surface(ray, ph);
        sets.shadow.push_back(spawn_ray_to(hit, w.light));
        sets.diffuse.push_back(diffuse_ray(hit, ray.d, rng));
    }
    for (const Ray& ray : sets.diffuse) {
        PrimHit ph;
        if (accel.intersect(ray, &ph))
            sets.bounce2.push_back(diffuse_ray(w.shapes.surface(ray, ph), ray.d, rng));
    }
    return sets;
}

// Three 10-bit coordinates interleaved (z, y, x from the top bit down).
uint32_t morton3(uint32_t x, uint32_t y, uint32_t z) {
    auto spread = [](uint32_t v) {
        v = (v | (v << 16)) & 0x030000FFu;
        v = (v | (v << 8)) & 0x0300F00Fu;
        v = (v | (v << 4)) & 0x030C30C3u;
        return (v | (v << 2)) & 0x09249249u;
    };
    return spread(x) | (spread(y) << 1) | (spread(z) << 2);
}

// The rays reordered as a ray stream would trace them (Garanzha and Loop 2010; Pharr et al.
// 1997): along a Morton curve through the origins' box, then by the octant of the direction.
// A radix sort of the keys (four passes of 9 bits), then a gather into `out`. The buffers are
// made before the clock starts, as a stream tracer keeps them: on this machine the first write
// to a page costs about as much as sorting it.
struct RaySorter {
    std::vector<uint64_t> keys, scratch;
    std::vector<Ray> out;

    explicit RaySorter(size_t n) : keys(n), scratch(n), out(n) {}

    // Returns the seconds the sort took.
    double sort(const std::vector<Ray>& rays) {
        auto t0 = Clock::now();
        Bounds3f b;
        for (const Ray& r : rays) b.extend(r.o);
        Vector3f extent = b.diagonal();
        auto cell = [](float v, float lo, float e) {
            float u = e > 0 ? (v - lo) / e : 0;
            return static_cast<uint32_t>(std::clamp(u * 1024.0f, 0.0f, 1023.0f));
        };
        // The key (30 + 3 bits) above the index (24 bits): equal keys keep their order.
        for (size_t i = 0; i < rays.size(); ++i) {
            const Ray& r = rays[i];
            uint32_t octant =
                uint32_t(r.d.x < 0) | uint32_t(r.d.y < 0) << 1 | uint32_t(r.d.z < 0) << 2;
            uint32_t m = morton3(cell(r.o.x, b.min.x, extent.x), cell(r.o.y, b.min.y, extent.y),
                                 cell(r.o.z, b.min.z, extent.z));
            keys[i] = (uint64_t(m) << 3 | octant) << 24 | i;
        }
        for (int shift = 24; shift < 24 + 36; shift += 9) {
            uint32_t count[513] = {};
            for (uint64_t k : keys) ++count[((k >> shift) & 511) + 1];
            for (int d = 0; d < 512; ++d) count[d + 1] += count[d];
            for (uint64_t k : keys) scratch[count[(k >> shift) & 511]++] = k;
            keys.swap(scratch);
        }
        for (size_t i = 0; i < rays.size(); ++i) out[i] = rays[keys[i] & 0xFFFFFF];
        return seconds(t0);
    }
};

// Traces all rays on `threads` threads; returns seconds and the hit count.
double trace(const Accel& accel, const std::vector<Ray>& rays, bool shadow, int threads, size_t* hits) {
    constexpr int kChunk = 4096;
    int chunks = static_cast<int>((rays.size() + kChunk - 1) / kChunk);
    std::vector<size_t> per_thread(threads, 0);
    auto t0 = Clock::now();
    parallel_for(chunks, threads, [&](int chunk, int thread) {
        size_t begin = size_t(chunk) * kChunk, end = std::min(rays.size(), begin + kChunk);
        size_t n = 0;
        for (size_t i = begin; i < end; ++i) {
            if (shadow) {
                n += accel.occluded(rays[i]);
            } else {
                PrimHit hit;
                n += accel.intersect(rays[i], &hit);
            }
        }
        per_thread[thread] += n;
    });
    double s = seconds(t0);
    *hits = 0;
    for (size_t n : per_thread) *hits += n;
    return s;
}

struct Figure {
    double lucent = 0, embree = 0;
    double ratio() const { return embree > 0 ? lucent / embree : 0; }
};

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"lucent-bench: Lucent's BVH against Embree 3 on the same rays"};
    std::string input, json_path;
    int runs = 5, size = 1024, copies = 1, threads = hardware_threads();
    app.add_option("input", input, "Mesh (.obj) or scene (.nff, .yaml)")->required();
    app.add_option("--json", json_path, "Write the figures as JSON");
    app.add_option("--runs", runs, "Runs per figure; the median is reported")->check(CLI::Range(1, 100));
    app.add_option("--size", size, "Camera resolution (size x size)")->check(CLI::Range(16, 8192));
    app.add_option("--copies", copies, "Place this many copies of a mesh (distinct triangles)")
        ->check(CLI::Range(1, 1000));
    app.add_option("--threads", threads, "Threads for the multi-threaded figures")->check(CLI::Range(1, 1024));
    std::string splits_name = "auto";
    app.add_option("--splits", splits_name,
                   "Lucent's mesh trees: auto (the default build), object (SAH object splits only) "
                   "or spatial (spatial splits for every mesh)")
        ->check(CLI::IsMember({"auto", "object", "spatial"}));
    bool robust = false;
    app.add_flag("--embree-robust", robust,
                 "Build Embree's scenes with RTC_SCENE_FLAG_ROBUST (its robust triangle test, "
                 "closer to Lucent's watertight one) instead of its default flags");
    CLI11_PARSE(app, argc, argv);
    const BvhSplits splits = splits_name == "object"    ? BvhSplits::Object
                             : splits_name == "spatial" ? BvhSplits::Spatial
                                                        : BvhSplits::Auto;

    Workload w;
    try {
        w = is_mesh_file(input) ? workload_from_mesh(input, copies, size) : workload_from_scene(input, size);
    } catch (const Error& e) {
        std::fprintf(stderr, "%s: error: %s\n", e.loc().to_string().c_str(), e.message().c_str());
        return 1;
    }
    size_t triangles = w.shapes.triangle_count(), primitives = w.shapes.size();
    std::printf("lucent-bench %s: %zu primitives (%zu triangles), %dx%d camera, %d threads, median of %d runs\n",
                input.c_str(), primitives, triangles, size, size, threads, runs);
    if (robust) std::printf("Embree: RTC_SCENE_FLAG_ROBUST\n");

    // Build times (all threads) and memory.
    Figure build, bytes;
    std::vector<double> t;
    std::unique_ptr<BvhAccel> bvh;
    for (int r = 0; r < runs; ++r) {
        bvh.reset();
        auto t0 = Clock::now();
        bvh = std::make_unique<BvhAccel>(w.shapes, threads, splits);
        t.push_back(seconds(t0));
    }
    build.lucent = median(t);
    bytes.lucent = double(bvh->bytes());
    if (triangles)
        std::printf("mesh trees: %s splits, %.3f references a triangle\n", splits_name.c_str(),
                    double(bvh->triangle_references()) / double(triangles));
    // What quantised nodes could save: the wide nodes' share of the accelerator's bytes.
    std::printf("wide nodes: %zu, %.1f%% of Lucent's bytes\n", bvh->node_count(),
                100.0 * double(bvh->node_count() * sizeof(WideNode)) / bytes.lucent);
#if defined(LUCENT_WITH_EMBREE)
    std::unique_ptr<EmbreeAccel> embree;
    t.clear();
    for (int r = 0; r < runs; ++r) {
        embree.reset();
        auto t0 = Clock::now();
        embree = std::make_unique<EmbreeAccel>(w.shapes, threads, robust);
        t.push_back(seconds(t0));
    }
    build.embree = median(t);
    bytes.embree = double(embree->bytes());
#endif
    double per = double(std::max<size_t>(1, triangles ? triangles : primitives));

    RaySets rays = make_rays(w, *bvh);
    if (rays.diffuse.size() > (1u << 24)) {
        std::fprintf(stderr, "lucent-bench: error: more than 2^24 rays; use a smaller --size\n");
        return 2;
    }
    // The diffuse rays of both bounces also in the order of a ray stream, with the sort's time.
    struct Stream {
        RaySorter sorter;
        double sort_s;
    };
    auto stream = [&](const std::vector<Ray>& in) {
        Stream s{RaySorter(in.size()), 0};
        std::vector<double> times;
        for (int r = 0; r < runs; ++r) times.push_back(s.sorter.sort(in));
        s.sort_s = median(times);
        return s;
    };
    const Stream diffuse_stream = stream(rays.diffuse), bounce2_stream = stream(rays.bounce2);
    struct Row {
        const char* name;
        const std::vector<Ray>* rays;
        bool shadow;
        Figure one, all;
    };
    Row rows[] = {{"camera", &rays.camera, false, {}, {}},
                  {"shadow", &rays.shadow, true, {}, {}},
                  {"diffuse", &rays.diffuse, false, {}, {}},
                  {"diffuse_sorted", &diffuse_stream.sorter.out, false, {}, {}},
                  {"bounce2", &rays.bounce2, false, {}, {}},
                  {"bounce2_sorted", &bounce2_stream.sorter.out, false, {}, {}}};
    int mismatches = 0;
    for (Row& row : rows) {
        for (int pass = 0; pass < 2; ++pass) {
            int n_threads = pass == 0 ? 1 : threads;
            Figure& f = pass == 0 ? row.one : row.all;
            std::vector<double> tl, te;
            size_t hits_l = 0, hits_e = 0;
            // Alternate the two so that both see the same machine load.
            for (int r = 0; r < runs; ++r) {
                tl.push_back(trace(*bvh, *row.rays, row.shadow, n_threads, &hits_l));
#if defined(LUCENT_WITH_EMBREE)
                te.push_back(trace(*embree, *row.rays, row.shadow, n_threads, &hits_e));
#endif
            }
            double mrays = row.rays->size() * 1e-6;
            f.lucent = mrays / median(tl);
#if defined(LUCENT_WITH_EMBREE)
            f.embree = mrays / median(te);
            if (pass == 0 && hits_l != hits_e) {
                ++mismatches;
                std::printf("note: %s rays: Lucent %zu hits, Embree %zu hits\n", row.name, hits_l, hits_e);
            }
#endif
        }
    }

    std::printf("\n%-22s %12s %12s %8s\n", "figure", "Lucent", "Embree", "ratio");
    std::printf("%-22s %12.4f %12.4f %8.2f\n", "build_s", build.lucent, build.embree, build.ratio());
    std::printf("%-22s %12.1f %12.1f %8.2f\n", "bytes_per_prim", bytes.lucent / per, bytes.embree / per,
                bytes.ratio());
    for (const Row& row : rows) {
        std::printf("%-22s %12.2f %12.2f %8.2f\n", fmt::format("Mrays/s {} 1t", row.name).c_str(),
                    row.one.lucent, row.one.embree, row.one.ratio());
        std::printf("%-22s %12.2f %12.2f %8.2f\n",
                    fmt::format("Mrays/s {} {}t", row.name, threads).c_str(), row.all.lucent,
                    row.all.embree, row.all.ratio());
    }
    auto ns_a_ray = [](const Stream& s, const std::vector<Ray>& in) {
        return 1e9 * s.sort_s / double(std::max<size_t>(1, in.size()));
    };
    std::printf("%-22s %12.1f\n", "sort ns/ray diffuse", ns_a_ray(diffuse_stream, rays.diffuse));
    std::printf("%-22s %12.1f\n", "sort ns/ray bounce2", ns_a_ray(bounce2_stream, rays.bounce2));
    std::printf("(ratio: Lucent / Embree; for rays above 1 means Lucent is faster, for build time and "
                "memory below 1 means Lucent is leaner)\n");

    if (!json_path.empty()) {
        Json j;
        auto add_figure = [&](const std::string& key, const Figure& f) {
            j[key] = f.lucent;
            j[key + "_embree"] = f.embree;
            j[key + "_ratio"] = f.ratio();
        };
        j["input"] = input;
        j["primitives"] = primitives;
        j["triangles"] = triangles;
        j["threads"] = threads;
        j["runs"] = runs;
        j["embree_robust"] = robust;
        add_figure("build_s", build);
        add_figure("bytes_per_tri", Figure{bytes.lucent / per, bytes.embree / per});
        for (const Row& row : rows) {
            add_figure(fmt::format("mrays_{}", row.name), row.all);
            add_figure(fmt::format("mrays_{}_1t", row.name), row.one);
        }
        j["rays_camera"] = rays.camera.size();
        j["rays_shadow"] = rays.shadow.size();
        j["rays_diffuse"] = rays.diffuse.size();
        j["rays_bounce2"] = rays.bounce2.size();
        j["sort_s_diffuse"] = diffuse_stream.sort_s;
        j["sort_s_bounce2"] = bounce2_stream.sort_s;
        j["hit_count_mismatches"] = mismatches;
        try {
            write_file_atomically(json_path, json_text(j));
        } catch (const std::exception& e) {
            std::fprintf(stderr, "lucent-bench: error: %s\n", e.what());
            return 2;
        }
    }
    return 0;
}
