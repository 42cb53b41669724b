// SPDX-License-Identifier: MIT
// Stochastic progressive photon mapping after Hachisuka and Jensen (2009) and pbrt-v3's
// SPPMIntegrator: each iteration an eye pass (visible points), a hash grid over them, a photon
// pass that deposits into it in exact integer sums, and the progressive radius update.
#include "lucent/render/sppm.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "lucent/core/frame.h"
#include "lucent/core/parallel.h"
#include "lucent/geometry/offset.h"
#include "lucent/render/distribution.h"
#include "lucent/render/path.h"
#include "lucent/render/progress.h"
#include "lucent/render/sampler.h"
#include "lucent/scene/scene.h"
#include "lucent/scene/surface_maps.h"

namespace lucent {
namespace {

// Where an eye path ended on a surface that is not purely specular.
struct VisiblePoint {
    Point3f p;
    Vector3f ng;  // the geometric normal, on the side the eye path came from
    Frame frame;
    Vector3f wo_local;
    Bsdf bsdf;
    Color beta;  // the eye path's throughput up to here
    int segments = 0;  // of the eye path, the eye ray included
    bool valid = false;
};

// The surface the ray hit, passing through alpha cut-outs; false if the ray leaves the scene.
bool next_surface(const Scene& scene, Ray& ray, SurfaceHit* hit) {
    for (int crossed = 0;; ++crossed) {
        if (!scene.intersect(ray, hit)) return false;
        const Material& m = scene.materials[hit->material];
        if (crossed >= kMaxCutoutCrossings || !is_cut_out(scene, m, *hit)) return true;
        ray = spawn_ray(*hit, ray.d, ray.t_max - hit->t);
    }
}

// Next-event estimation at a visible point: one light chosen by power (the environment
// included), unweighted, since no BSDF-sampled ray leaves a visible point.
Color direct_light(const Scene& scene, const SurfaceHit& hit, const Bsdf& bsdf,
                   const Frame& frame, const Vector3f& wo_local, const Vector3f& ng,
                   Sampler& sampler, RayStats& stats) {
    const float u_choice = sampler.get_1d();
    const Point2f u_point = sampler.get_2d();
    const float u_pick = sampler.get_1d();
    if (scene.light_choice.empty()) return Color(0);
    const int light = int(scene.light_choice.sample(u_choice));
    const float pmf = scene.light_choice.pmf(light);
    LightLiSample ls;
    bool sampled;
    if (light == scene.environment_choice()) {
        ls.infinite = true;
        sampled = scene.environment.sample(u_point, &ls.wi, &ls.L, &ls.pdf);
    } else {
        sampled = sample_li(scene.lights[light], hit.p, u_point, u_pick, &ls);
    }
    if (!sampled || !(ls.pdf > 0) || ls.L.is_black()) return Color(0);
    Vector3f wi_local = frame.to_local(ls.wi);
    Color f = bsdf_f(bsdf, wo_local, wi_local) * std::fabs(wi_local.z);
    bool transmits = (bsdf_flags(bsdf) & kBsdfTransmission) != 0;
    if (f.is_black() || !(transmits || dot(ng, ls.wi) > 0)) return Color(0);
    Ray shadow = ls.infinite ? spawn_ray(hit, ls.wi) : spawn_ray_to(hit, ls.target);
    ++stats.shadow;
    if (occluded_with_cutouts(scene, shadow)) {
        ++stats.shadow_blocked;
        return Color(0);
    }
    return f * ls.L * (1 / (pmf * ls.pdf));
}

// The eye pass: follows specular bounces to the first surface that is not purely specular,
// adding the emission it sees and the direct light there; fills vp (if given) with that point.
Color trace_eye(const Scene& scene, Ray ray, Sampler& sampler, RayStats& stats,
                VisiblePoint* vp) {
    Color L(0), beta(1);
    for (int segment = 1;; ++segment) {
        SurfaceHit hit;
        if (!next_surface(scene, ray, &hit)) {
            L += beta * scene.escaped(ray.d);
            break;
        }
        if (segment == 1) ++stats.camera_hits;
        const Material& m = scene.materials[hit.material];
        // Only specular bounces lead here, which no light sample competes with.
        L += beta * emitted_at(scene, m, hit);
        Bsdf bsdf = bsdf_at(scene, m, hit);
        Vector3f wo = -ray.d, ng;
        Frame frame = shading_frame(scene, m, hit, bsdf, wo, &ng);
        Vector3f wo_local = frame.to_local(wo);
        // Paths have at most max_depth segments, as the path tracer's: the light sample and
        // the photons need one more.
        if (segment >= scene.settings.max_depth) break;
        if (bsdf_flags(bsdf) & (kBsdfDiffuse | kBsdfGlossy)) {
            L += beta * direct_light(scene, hit, bsdf, frame, wo_local, ng, sampler, stats);
            if (vp) *vp = VisiblePoint{hit.p, ng, frame, wo_local, bsdf, beta, segment, true};
            break;
        }
        float u_lobe = sampler.get_1d();
        Point2f u_bsdf = sampler.get_2d();
        BsdfSample bs;
        if (!sample_bsdf(bsdf, wo_local, u_lobe, u_bsdf, &bs) || !(bs.pdf > 0) ||
            bs.f.is_black())
            break;
        beta *= bs.f * (std::fabs(bs.wi.z) / bs.pdf);
        ++(bs.is_transmission() ? stats.refracted : stats.reflected);
        ray = spawn_ray(hit, normalize(frame.from_local(bs.wi)));
    }
    return L;
}

// The photons' random numbers: a sample stream of its own per iteration (a pixel column no
// image has), photon i its sample i, so that Sobol's points spread the photons evenly.
Sampler photon_sampler(const Scene& scene) {
    SamplerKind kind;
    parse_sampler_kind(scene.settings.sampler, &kind);
    if (kind == SamplerKind::Stratified) kind = SamplerKind::Sobol;  // no fixed batch of photons
    return Sampler(kind, 1, scene.settings.seed);
}

// Russian roulette's survival test on the photon's luminance (pbrt-v3's rule): a photon whose
// bounce kept a share s < 1 of its power goes on with probability s, and is reweighted.
bool survives(Color& beta, const Color& next, float u) {
    float before = luminance(beta), after = luminance(next);
    if (!(before > 0) || !(after > 0)) return false;
    float q = std::max(0.0f, 1 - after / before);
    if (u < q) return false;
    beta = next * (1 / (1 - q));
    return true;
}

}  // namespace

Color trace_sppm_eye(const Scene& scene, const Ray& ray, Sampler& sampler, RayStats& stats,
                     RayObserver*) {
    return trace_eye(scene, ray, sampler, stats, nullptr);
}

float default_sppm_radius(const Scene& scene) {
    int size = std::max(scene.camera.width(), scene.camera.height());
    return 4 * 2 * scene.scene_radius / float(std::max(size, 1));
}

SppmPlan make_sppm_plan(const Scene& scene) {
    const RenderSettings& s = scene.settings;
    SppmPlan plan;
    plan.iterations = s.spp;
    if (plan.iterations < 1) throw std::invalid_argument("sppm needs at least 1 iteration (--spp)");
    if (!(s.sppm_alpha > 0 && s.sppm_alpha < 1))
        throw std::invalid_argument(
            fmt::format("sppm alpha must be in (0, 1), got {}", s.sppm_alpha));
    plan.alpha = s.sppm_alpha;
    if (s.photons < 0)
        throw std::invalid_argument(
            fmt::format("the photon count must be positive, got {}", s.photons));
    plan.photons = s.photons > 0 ? s.photons : scene.camera.width() * scene.camera.height();
    if (!(s.sppm_radius >= 0) || !std::isfinite(s.sppm_radius))
        throw std::invalid_argument(
            fmt::format("the sppm radius must be positive, got {}", s.sppm_radius));
    plan.radius = s.sppm_radius > 0 ? s.sppm_radius : default_sppm_radius(scene);
    if (scene.light_choice.empty())
        throw std::invalid_argument(
            "sppm traces photons from the lights, and the scene has none (no light, no "
            "emitting shape, a black environment)");
    return plan;
}

void trace_photons(const Scene& scene, int iteration, int count, int threads,
                   const std::function<void(const PhotonHit& hit, int thread)>& landing,
                   std::vector<RayStats>& per_thread, std::vector<uint64_t>* emitted) {
    // A photon's segments and the eye path's (one at least) make the path: at most max_depth.
    const int max_depth = scene.settings.max_depth - 1;
    const int lights = int(scene.light_choice.size());
    // Blocks of photons, so that a thread keeps its sampler's per-iteration keys.
    constexpr int kBlock = 256;
    const int blocks = (count + kBlock - 1) / kBlock;
    std::vector<std::vector<uint64_t>> sent(per_thread.size(), std::vector<uint64_t>(lights));
    parallel_for(blocks, threads, [&](int block, int thread) {
        RayStats& stats = per_thread[thread];
        Sampler sampler = photon_sampler(scene);
        const int end = std::min(count, (block + 1) * kBlock);
        for (int i = block * kBlock; i < end; ++i) {
            sampler.start_pixel_sample(-1, iteration, i);
            const float u_light = sampler.get_1d();
            const float u_pick = sampler.get_1d();
            const Point2f u_position = sampler.get_2d();
            const Point2f u_direction = sampler.get_2d();
            PhotonHit photon;
            photon.light = int(scene.light_choice.sample(u_light));
            ++sent[thread][photon.light];
            LightEmission e;
            bool ok = photon.light == scene.environment_choice()
                          ? sample_environment_emission(scene.environment, scene.scene_center,
                                                        scene.scene_radius, u_position,
                                                        u_direction, &e)
                          : sample_emission(scene.lights[photon.light], scene.scene_center,
                                            scene.scene_radius, u_position, u_direction, u_pick,
                                            &e);
            if (!ok || e.power.is_black()) continue;
            ++stats.photons;
            Color beta = e.power * (1 / scene.light_choice.pmf(photon.light));
            Ray ray{e.origin, e.direction};
            for (int depth = 0; depth < max_depth; ++depth) {
                SurfaceHit hit;
                ++stats.photon_rays;
                if (!next_surface(scene, ray, &hit)) break;
                const Material& m = scene.materials[hit.material];
                Bsdf bsdf = bsdf_at(scene, m, hit);
                Vector3f wo = -ray.d, ng;
                Frame frame = shading_frame(scene, m, hit, bsdf, wo, &ng);
                if (bsdf_flags(bsdf) & (kBsdfDiffuse | kBsdfGlossy)) {
                    photon.depth = depth;
                    photon.p = hit.p;
                    photon.ng = ng;
                    photon.wi = wo;
                    photon.power = beta;
                    landing(photon, thread);
                }
                // Photons carry importance's adjoint: no 1 / eta^2 on refraction.
                const float u_lobe = sampler.get_1d();
                const Point2f u_bsdf = sampler.get_2d();
                const float u_roulette = sampler.get_1d();
                BsdfSample bs;
                if (!sample_bsdf(bsdf, frame.to_local(wo), u_lobe, u_bsdf, &bs,
                                 TransportMode::Importance) ||
                    !(bs.pdf > 0) || bs.f.is_black())
                    break;
                Vector3f wi = normalize(frame.from_local(bs.wi));
                if (!bs.is_specular()) photon.specular_only = false;
                if (!survives(beta, beta * bs.f * (std::fabs(bs.wi.z) / bs.pdf), u_roulette))
                    break;
                ray = spawn_ray(hit, wi);
            }
        }
    });
    if (emitted) {
        emitted->assign(lights, 0);
        for (const auto& t : sent)
            for (int l = 0; l < lights; ++l) (*emitted)[l] += t[l];
    }
}

void sppm_update(SppmPixel& p, int64_t m, const Color& phi, float alpha) {
    p.last_photons = m;
    if (m <= 0) return;
    const double n = p.photons, kept = n + double(alpha) * double(m);
    const double ratio = kept / (n + double(m));  // (r' / r)^2
    p.radius = float(double(p.radius) * std::sqrt(ratio));
    p.flux = (p.flux + phi) * float(ratio);
    p.photons = float(kept);
}

namespace {

// The least cosine between a photon's surface normal and a visible point's for the photon to
// count there.
constexpr float kSameSurface = 0.9f;

// The hash grid over the visible points (pbrt-v3's): cells of the largest radius's diameter, so
// that a point's sphere touches at most 8 of them; each cell lists the points whose spheres
// reach it, in a table of lists laid out by counting (no allocation per point).
class VisibleGrid {
public:
    void build(const std::vector<VisiblePoint>& points, const std::vector<SppmPixel>& pixels) {
        m_bounds = Bounds3f();
        float r_max = 0;
        size_t live = 0;
        for (size_t i = 0; i < points.size(); ++i)
            if (points[i].valid) {
                m_bounds.extend(points[i].p);
                r_max = std::max(r_max, pixels[i].radius);
                ++live;
            }
        m_size = 1;
        while (m_size < live) m_size *= 2;
        m_start.assign(m_size + 1, 0);
        m_entries.clear();
        if (live == 0) return;
        m_cell = 2 * r_max;
        auto for_cells = [&](size_t i, auto&& f) {
            const float r = pixels[i].radius;
            int lo[3], hi[3];
            cell_of(points[i].p - Vector3f(r, r, r), lo);
            cell_of(points[i].p + Vector3f(r, r, r), hi);
            for (int z = lo[2]; z <= hi[2]; ++z)
                for (int y = lo[1]; y <= hi[1]; ++y)
                    for (int x = lo[0]; x <= hi[0]; ++x) f(hash(x, y, z));
        };
        for (size_t i = 0; i < points.size(); ++i)
            if (points[i].valid) for_cells(i, [&](size_t h) { ++m_start[h + 1]; });
        for (size_t h = 0; h < m_size; ++h) m_start[h + 1] += m_start[h];
        m_entries.resize(m_start[m_size]);
        std::vector<uint32_t> fill(m_start.begin(), m_start.end() - 1);
        for (size_t i = 0; i < points.size(); ++i)
            if (points[i].valid)
                for_cells(i, [&](size_t h) { m_entries[fill[h]++] = uint32_t(i); });
    }

    /// Calls f(point index) for each visible point whose sphere may hold p.
    template <typename F>
    void for_each_near(const Point3f& p, F&& f) const {
        if (m_entries.empty()) return;
        int c[3];
        cell_of(p, c);
        size_t h = hash(c[0], c[1], c[2]);
        for (uint32_t k = m_start[h]; k < m_start[h + 1]; ++k) f(m_entries[k]);
    }

private:
    void cell_of(const Point3f& p, int c[3]) const {
        const float v[3] = {p.x - m_bounds.min.x, p.y - m_bounds.min.y, p.z - m_bounds.min.z};
        for (int a = 0; a < 3; ++a)
            c[a] = int(std::clamp(std::floor(v[a] / m_cell), -1e9f, 1e9f));
    }
    size_t hash(int x, int y, int z) const {
        uint64_t h = uint64_t(uint32_t(x)) * 73856093u ^ uint64_t(uint32_t(y)) * 19349663u ^
                     uint64_t(uint32_t(z)) * 83492791u;
        return size_t(h & (m_size - 1));
    }

    Bounds3f m_bounds;
    float m_cell = 1;
    size_t m_size = 1;
    std::vector<uint32_t> m_start, m_entries;
};

// A visible point's photon sums for one iteration, in fixed point so that any thread count adds
// them to the same bits: each deposit is rounded on its own, the integer sums are exact.
struct Deposits {
    std::atomic<int64_t> phi[3] = {0, 0, 0};
    std::atomic<int64_t> m = 0;
};

}  // namespace

void SppmIntegrator::render(const Scene& scene, SampleFilm& film, const RenderOptions& options,
                            RayStats* stats) const {
    RenderOptions all = options;
    all.stop = nullptr;  // a render that returns no count runs to the end
    render_iterations(scene, film, all, stats);
}

int SppmIntegrator::render_iterations(const Scene& scene, SampleFilm& film,
                                      const RenderOptions& options, RayStats* stats) const {
    const SppmPlan sppm = make_sppm_plan(scene);
    const SamplingPlan plan = make_sampling_plan(scene.settings);
    const int width = film.width(), height = film.height();
    const size_t n = size_t(width) * height;
    const int threads = std::max(1, options.threads);
    std::vector<RayStats> per_thread(threads);
    std::vector<SppmPixel> pixels(n);
    for (SppmPixel& p : pixels) p.radius = sppm.radius;
    std::vector<VisiblePoint> points(n);
    std::vector<Deposits> deposits(n);
    VisibleGrid grid;
    // Each photon carries about the total power (it is divided by its light's probability):
    // 2^28 units of it keep every deposit exact to 4e-9 of that, and leave room for 2^35 such
    // deposits in a sum.
    double total = 0;
    for (const Light& l : scene.lights) total += light_power(l, scene.scene_radius);
    if (scene.environment_choice() >= 0)
        total += kPi * scene.scene_radius * scene.scene_radius *
                 scene.environment.luminance_integral();
    const double unit = 0x1p28 / std::max(total, 1e-30);
    ProgressBar progress(sppm.iterations, options.progress);
    int done = 0;
    for (int iteration = 0; iteration < sppm.iterations; ++iteration) {
        if (options.stop && options.stop()) break;
        // 1. The eye pass: one sample a pixel, row by row.
        parallel_for(height, threads, [&](int y, int thread) {
            RayStats& local = per_thread[thread];
            Sampler sampler(plan.sampler, plan.spp, plan.seed);
            for (int x = 0; x < width; ++x) {
                size_t i = size_t(y) * width + x;
                Point2f film_position;
                Ray ray = pixel_sample_ray(scene, plan, sampler, x, y, iteration, &film_position);
                ++local.camera;
                points[i].valid = false;
                Color L = trace_eye(scene, ray, sampler, local, &points[i]);
                if (std::isfinite(L.r) && std::isfinite(L.g) && std::isfinite(L.b))
                    pixels[i].direct += L;
                else
                    local.note_sample_problem(SampleProblem::NaN, x, y);
            }
        });
        // 2. The grid over this iteration's visible points and their radii.
        grid.build(points, pixels);
        // 3. The photon pass.
        auto deposit = [&](const PhotonHit& hit, int) {
            if (hit.depth == 0) return;  // direct light: the eye pass's next-event estimate
            grid.for_each_near(hit.p, [&](uint32_t i) {
                const VisiblePoint& vp = points[i];
                if (vp.segments + hit.depth + 1 > scene.settings.max_depth) return;
                const float r = pixels[i].radius;
                Vector3f d = hit.p - vp.p;
                if (dot(d, d) > r * r) return;
                // Photons on another surface within the radius (the other wall of a corner, the
                // other side of a thin wall) are not this surface's light.
                if (dot(hit.ng, vp.ng) < kSameSurface) return;
                Color phi = hit.power * bsdf_f(vp.bsdf, vp.wo_local, vp.frame.to_local(hit.wi));
                if (!(std::isfinite(phi.r) && std::isfinite(phi.g) && std::isfinite(phi.b)))
                    return;  // a broken photon must not spoil the pixel
                const float c[3] = {phi.r, phi.g, phi.b};
                for (int k = 0; k < 3; ++k) {
                    double q = std::clamp(double(c[k]) * unit, -0x1p52, 0x1p52);
                    deposits[i].phi[k].fetch_add(int64_t(std::llround(q)),
                                                 std::memory_order_relaxed);
                }
                deposits[i].m.fetch_add(1, std::memory_order_relaxed);
            });
        };
        trace_photons(scene, iteration, sppm.photons, threads, deposit, per_thread);
        // 4. The progressive update of every pixel that has a visible point.
        for (size_t i = 0; i < n; ++i) {
            Deposits& d = deposits[i];
            int64_t m = d.m.exchange(0, std::memory_order_relaxed);
            Color phi(float(double(d.phi[0].exchange(0)) / unit),
                      float(double(d.phi[1].exchange(0)) / unit),
                      float(double(d.phi[2].exchange(0)) / unit));
            if (points[i].valid)
                sppm_update(pixels[i], m, points[i].beta * phi, sppm.alpha);
            else
                pixels[i].last_photons = 0;
        }
        if (on_iteration) on_iteration(iteration, pixels);
        done = iteration + 1;
        progress.tick();
    }
    progress.finish();
    // L = direct / iterations + tau / (photons emitted * pi r^2).
    const double emitted = double(sppm.photons) * std::max(done, 1);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const SppmPixel& p = pixels[size_t(y) * width + x];
            Color L = p.direct * (1.0f / std::max(done, 1));
            if (p.radius > 0)
                L += p.flux * float(1 / (emitted * kPi * double(p.radius) * p.radius));
            film.at(x, y) = PixelSum();
            film.at(x, y).add(L, 1);
        }
    if (stats)
        for (const RayStats& s : per_thread) stats->add(s);
    return done;
}

}  // namespace lucent
