// SPDX-License-Identifier: MIT
// Samples per pixel, adaptive refinement, filtered splatting and a merge in a fixed order, so
// that the image does not depend on the number of threads.
#include "lucent/render/distribution.h"

#include <algorithm>
#include <cmath>
#include <mutex>
#include <numeric>
#include <stdexcept>
#include <vector>

#include "lucent/core/parallel.h"
#include "lucent/render/progress.h"
#include "lucent/scene/scene.h"

namespace lucent {
namespace {


// Adds the sample at image position p with the filter's weight for pixel (x, y).
template <typename Sum>
inline void add_sample(Sum& pixel, const FilterTable& filter, int x, int y, Point2f p,
                       const Color& L) {
    float wy = filter.evaluate_1d(y + 0.5f - p.y);
    if (wy == 0) return;
    float w = wy * filter.evaluate_1d(x + 0.5f - p.x);
    if (w != 0) pixel.add(L, w);
}

// The pixels [x0, x1) x [y0, y1) of tile number `tile`, tiles numbered row by row.
struct TileRect {
    int x0, y0, x1, y1;
};
TileRect tile_rect(int tile, int tiles_x, int width, int height) {
    int x0 = (tile % tiles_x) * kTileSize, y0 = (tile / tiles_x) * kTileSize;
    return {x0, y0, std::min(x0 + kTileSize, width), std::min(y0 + kTileSize, height)};
}

// The samples of one tile, splatted into the tile grown by the filter's reach on each side.
struct TileBuffer {
    int x0 = 0, y0 = 0;  // image position of the buffer's first pixel (may be negative)
    int size = 0;        // buffer edge in pixels
    std::vector<PixelSum> pixels;
};

bool is_finite(const Color& c) {
    return std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b);
}

}  // namespace

SamplingPlan make_sampling_plan(const RenderSettings& s) {
    SamplingPlan plan;
    if (s.spp < 1) throw std::invalid_argument("samples per pixel must be at least 1");
    plan.spp = s.spp;
    if (!parse_sampler_kind(s.sampler, &plan.sampler))
        throw std::invalid_argument("unknown sampler '" + s.sampler +
                                    "' (known: independent, stratified, sobol)");
    plan.seed = s.seed;
    FilterKind filter;
    if (!parse_filter_kind(s.filter, &filter))
        throw std::invalid_argument("unknown filter '" + s.filter +
                                    "' (known: box, tent, gaussian, mitchell)");
    if (s.filter_radius < 0 || s.filter_radius > 16)
        throw std::invalid_argument("filter radius must be in (0, 16] pixels");
    plan.filter = make_filter(filter, s.filter_radius);
    plan.adaptive_threshold = s.adaptive_threshold;
    plan.max_spp = s.adaptive_threshold > 0 ? (s.max_spp > 0 ? s.max_spp : 16 * s.spp) : s.spp;
    plan.max_spp = std::max(plan.max_spp, plan.spp);
    plan.estimator = s.integrator.empty() ? &default_estimator() : find_estimator(s.integrator);
    if (!plan.estimator)
        throw std::invalid_argument("unknown integrator '" + s.integrator +
                                    "' (known: " + estimator_names() + ")");
    return plan;
}

Ray pixel_sample_ray(const Scene& scene, const SamplingPlan& plan, Sampler& sampler, int x,
                     int y, int index, Point2f* film_position, const Ray* centre) {
    sampler.start_pixel_sample(x, y, index);
    // The pixel position is always drawn first so that the later dimensions (lens, time,
    // lights, lobes) are the same ones at any sample count; one sample goes through the centre.
    Point2f jitter(0.5f, 0.5f);
    if (plan.max_spp > 1)
        jitter = sampler.get_pixel_2d();
    else
        sampler.skip(2);
    Point2f film(x + jitter.x, y + jitter.y);
    // Dimensions 2-4 are the lens and the shutter, drawn only when the camera has them.
    Point2f lens(0.5f, 0.5f);
    float u_time = 0;
    if (scene.camera.has_lens())
        lens = sampler.get_2d();
    else
        sampler.skip(2);
    if (scene.camera.has_shutter())
        u_time = sampler.get_1d();
    else
        sampler.skip(1);
    *film_position = film;
    return centre ? *centre : scene.camera.generate_ray(film, lens, u_time);
}

Color trace_pixel_sample(const Scene& scene, const SamplingPlan& plan, Sampler& sampler, int x,
                         int y, int index, Point2f* film_position, RayStats& stats,
                         RayObserver* observer, const Ray* centre) {
    Ray ray = pixel_sample_ray(scene, plan, sampler, x, y, index, film_position, centre);
    ++stats.camera;
    if (observer) observer->begin_ray(RayKind::Camera, ray, 1, Color(1));
    Color L = plan.estimator->li(scene, ray, sampler, stats, observer);
    if (observer) observer->end_ray(L);
    stats.sample_dimensions += sampler.dimension() - (scene.camera.has_lens() ? 0 : 2) -
                               (scene.camera.has_shutter() ? 0 : 1);
    return L;
}

namespace {

// One pass over pixel (x, y): up to `batch` more samples, never past the end of an adaptive
// batch of spp, each finite one handed to splat(film_position, radiance) in order. At the end of
// a batch the pixel is done unless it is adaptive, its samples disagree by more than the
// threshold and max_spp leaves room for another batch. Broken samples (NaN, infinite) are
// counted in stats with their pixel and dropped; negative ones are counted and kept. `centre`
// is the pixel's one eye ray where for_each_tile_pixel made it.
template <typename Splat>
void sample_pass(const Scene& scene, const SamplingPlan& plan, int batch, int32_t sample_end,
                 Sampler& sampler, int x, int y, PixelProgress& pixel, PixelSpread* spread,
                 RayStats& stats, const Ray* centre, Splat&& splat) {
    if (pixel.done) return;
    int n = std::min(batch, plan.spp - pixel.taken % plan.spp);
    if (sample_end > 0) n = std::min(n, sample_end - pixel.taken);
    for (int i = 0; i < n; ++i) {
        Point2f p;
        const int index = pixel.taken + i;
        Color L = trace_pixel_sample(scene, plan, sampler, x, y, index, &p, stats, nullptr,
                                     index == 0 ? centre : nullptr);
        if (!is_finite(L)) {
            bool nan = std::isnan(L.r) || std::isnan(L.g) || std::isnan(L.b);
            stats.note_sample_problem(nan ? SampleProblem::NaN : SampleProblem::Infinite, x, y);
            continue;  // a broken sample must not spoil the image
        }
        if (L.r < 0 || L.g < 0 || L.b < 0) stats.note_sample_problem(SampleProblem::Negative, x, y);
        splat(p, L);
        if (spread) spread->add(luminance(L));
    }
    pixel.taken += n;
    if (sample_end > 0 && pixel.taken >= sample_end)
        pixel.done = 1;
    else if (pixel.taken % plan.spp == 0)
        pixel.done = !(spread && pixel.taken + plan.spp <= plan.max_spp &&
                       spread->relative_error() > plan.adaptive_threshold);
}

// Every pixel of the listed tiles, on `threads` threads: pixel(x, y, sampler, stats, centre),
// with a sampler for each tile and the stats of the thread; a tile ticks the progress when it is
// done. With one sample a pixel, `centre` is the pixel's eye ray, made with the rest of its row
// of the tile where the camera allows (Camera::generate_centre_rays); otherwise null.
template <typename PixelFn>
void for_each_tile_pixel(const Scene& scene, const std::vector<int>& list, int tiles_x, int width,
                         int height, const SamplingPlan& plan, int threads,
                         std::vector<RayStats>& per_thread, ProgressBar& progress,
                         PixelFn&& pixel) {
    static_assert(kTileSize <= Camera::kCentreRays, "a tile's row of eye rays at once");
    parallel_for(int(list.size()), threads, [&](int item, int thread) {
        Sampler sampler(plan.sampler, plan.spp, plan.seed);
        TileRect t = tile_rect(list[size_t(item)], tiles_x, width, height);
        Ray row[Camera::kCentreRays];
        for (int y = t.y0; y < t.y1; ++y) {
            const bool centres = plan.max_spp == 1 &&
                                 scene.camera.generate_centre_rays(t.x0, y, t.x1 - t.x0, row);
            for (int x = t.x0; x < t.x1; ++x)
                pixel(x, y, sampler, per_thread[thread], centres ? &row[x - t.x0] : nullptr);
        }
        progress.tick();
    });
}

// How many pixels beyond its own a sample can reach.
int filter_reach(const FilterTable& filter) {
    return std::max(0, static_cast<int>(std::ceil(filter.radius() - 0.5f)));
}

// One pass of a filter that reaches past the pixel: each tile's samples are splatted into a
// buffer of the tile grown by the reach, which is then added into the film. The sums are exact,
// so the order in which the threads add their tiles does not show. Tiles whose pixels are all
// done are skipped.
template <typename TileActive>
void run_filtered_pass(const Scene& scene, const SamplingPlan& plan, const FilterTable& filter,
                       int reach, int batch, int32_t sample_end, SampleFilm& film,
                       ZeroedVector<PixelProgress>& pixels, ZeroedVector<PixelSpread>& spread,
                       const std::vector<int>& list, int tiles_x, int threads,
                       std::vector<RayStats>& per_thread, TileActive&& tile_active,
                       ProgressBar& progress) {
    const int width = film.width(), height = film.height();
    const int tiles = int(list.size());
    std::mutex merge_mutex;
    auto merge = [&](const TileBuffer& b) {
        std::lock_guard lock(merge_mutex);
        for (int by = 0; by < b.size; ++by) {
            int y = b.y0 + by;
            if (y < 0 || y >= height) continue;
            for (int bx = 0; bx < b.size; ++bx) {
                int x = b.x0 + bx;
                if (x < 0 || x >= width) continue;
                film.at(x, y).add(b.pixels[size_t(by) * b.size + bx]);
            }
        }
    };

    parallel_for(tiles, threads, [&](int tile, int thread) {
        RayStats& local = per_thread[thread];
        TileRect t = tile_rect(list[tile], tiles_x, width, height);
        if (tile_active(t)) {
            Sampler sampler(plan.sampler, plan.spp, plan.seed);
            TileBuffer b;
            b.x0 = t.x0 - reach;
            b.y0 = t.y0 - reach;
            b.size = kTileSize + 2 * reach;
            b.pixels.resize(size_t(b.size) * b.size);
            auto splat = [&](Point2f p, const Color& L) {
                // Pixels whose centres lie within the radius: x + 0.5 - p.x in (-radius, radius].
                int px0 = static_cast<int>(std::floor(p.x - 0.5f - filter.radius()));
                int px1 = static_cast<int>(std::ceil(p.x - 0.5f + filter.radius()));
                int py0 = static_cast<int>(std::floor(p.y - 0.5f - filter.radius()));
                int py1 = static_cast<int>(std::ceil(p.y - 0.5f + filter.radius()));
                px0 = std::max(px0, b.x0);
                py0 = std::max(py0, b.y0);
                px1 = std::min(px1, b.x0 + b.size - 1);
                py1 = std::min(py1, b.y0 + b.size - 1);
                for (int y = py0; y <= py1; ++y) {
                    float wy = filter.evaluate_1d(y + 0.5f - p.y);
                    if (wy == 0) continue;
                    for (int x = px0; x <= px1; ++x) {
                        float w = wy * filter.evaluate_1d(x + 0.5f - p.x);
                        if (w == 0) continue;
                        b.pixels[size_t(y - b.y0) * b.size + (x - b.x0)].add(L, w);
                    }
                }
            };
            for (int y = t.y0; y < t.y1; ++y)
                for (int x = t.x0; x < t.x1; ++x)
                    sample_pass(scene, plan, batch, sample_end, sampler, x, y,
                                pixels[size_t(y) * width + x],
                                spread.empty() ? nullptr : &spread[size_t(y) * width + x], local,
                                nullptr, splat);
            merge(b);
        }
        progress.tick();
    });
}

}  // namespace

double PixelSpread::relative_error() const {
    if (n < 2) return 0;
    double variance = m2 / (n - 1);
    return std::sqrt(variance / n) / std::max(mean, 0.05);
}

bool RenderState::complete() const {
    return std::all_of(pixels.begin(), pixels.end(), [](const PixelProgress& p) { return p.done; });
}

uint64_t RenderState::samples() const {
    uint64_t n = 0;
    for (const PixelProgress& p : pixels) n += uint64_t(p.taken);
    return n;
}

int pass_samples(const SamplingPlan& plan) { return std::max(1, (plan.spp + 15) / 16); }

Color render_one_pixel(const Scene& scene, int px, int py, RayStats& stats) {
    const SamplingPlan plan = make_sampling_plan(scene.settings);
    const FilterTable filter(plan.filter);
    const int reach = filter_reach(filter);
    const int width = scene.camera.width(), height = scene.camera.height();
    Sampler sampler(plan.sampler, plan.spp, plan.seed);
    const int batch = pass_samples(plan);
    // Every sample of every pixel within reach, splatted into this one: the sums are exact, so
    // neither the render's tiles nor its passes need to be followed.
    PixelSum total;
    for (int y = std::max(0, py - reach); y <= std::min(height - 1, py + reach); ++y)
        for (int x = std::max(0, px - reach); x <= std::min(width - 1, px + reach); ++x) {
            PixelProgress progress;
            PixelSpread spread;
            while (!progress.done)
                sample_pass(scene, plan, batch, 0, sampler, x, y, progress,
                            plan.adaptive_threshold > 0 ? &spread : nullptr, stats, nullptr,
                            [&](Point2f p, const Color& L) {
                                add_sample(total, filter, px, py, p, L);
                            });
        }
    return total.value();
}

Film Integrator::render_image(const Scene& scene, const RenderOptions& options,
                              RayStats* stats) const {
    SampleFilm sums(scene.camera.width(), scene.camera.height());
    render(scene, sums, options, stats);
    return develop(sums, scene.camera.sensor());
}

void DistributionIntegrator::render(const Scene& scene, SampleFilm& film,
                                    const RenderOptions& options, RayStats* stats) const {
    RenderState state(film.width(), film.height());
    RenderOptions all = options;
    all.stop = nullptr;  // a render without state to return runs to the end
    render_passes(scene, state, all, stats);
    film = std::move(state.film);
}

bool DistributionIntegrator::finishes_pixels_at_once(const Scene& scene) {
    const SamplingPlan plan = make_sampling_plan(scene.settings);
    const int batch = pass_samples(plan);
    const int passes = (plan.max_spp + batch - 1) / batch;
    return passes == 1 && plan.adaptive_threshold <= 0 &&
           filter_reach(FilterTable(plan.filter)) == 0;
}

Film DistributionIntegrator::render_finished_pixels(const Scene& scene,
                                                    const RenderOptions& options,
                                                    RayStats* stats) const {
    const SamplingPlan plan = make_sampling_plan(scene.settings);
    const FilterTable filter(plan.filter);
    const int width = scene.camera.width(), height = scene.camera.height();
    const int tiles_x = (width + kTileSize - 1) / kTileSize;
    const int tiles = tiles_x * ((height + kTileSize - 1) / kTileSize);
    const int threads = std::max(1, options.threads);
    const int batch = pass_samples(plan);
    Film image(width, height);  // zero pages: the render threads touch them first
    std::vector<RayStats> per_thread(threads);
    ProgressBar progress(tiles, options.progress);
    std::vector<int> all(size_t(tiles), 0);
    std::iota(all.begin(), all.end(), 0);
    // The reach == 0 branch of render_passes, with the sums and progress in registers.
    for_each_tile_pixel(scene, all, tiles_x, width, height, plan, threads, per_thread, progress,
                        [&](int x, int y, Sampler& sampler, RayStats& local, const Ray* centre) {
                            PixelAccumulator sum;
                            PixelProgress pixel;
                            sample_pass(scene, plan, batch, 0, sampler, x, y, pixel, nullptr,
                                        local, centre, [&](Point2f p, const Color& L) {
                                            add_sample(sum, filter, x, y, p, L);
                                        });
                            image.at(x, y) = sum.value();
                        });
    progress.finish();
    if (stats)
        for (const RayStats& s : per_thread) stats->add(s);
    return image;
}

bool DistributionIntegrator::render_passes(const Scene& scene, RenderState& state,
                                           const RenderOptions& options, RayStats* stats) const {
    const SamplingPlan plan = make_sampling_plan(scene.settings);
    const FilterTable filter(plan.filter);
    const int reach = filter_reach(filter);
    SampleFilm& film = state.film;
    const int width = film.width(), height = film.height();
    const int tiles_x = (width + kTileSize - 1) / kTileSize;
    const int tiles_y = (height + kTileSize - 1) / kTileSize;
    const int tiles = tiles_x * tiles_y;
    const int threads = std::max(1, options.threads);
    const int batch = pass_samples(plan);
    // Every pass of a fixed-count render; adaptive ones may end before their last.
    const int passes = (plan.max_spp + batch - 1) / batch;

    // The tiles to render: all, or those the caller (a farm's worker) was given.
    std::vector<int> list = options.tiles;
    if (list.empty())
        for (int t = 0; t < tiles; ++t) list.push_back(t);
    const int listed = int(list.size());

    // Only adaptive renders keep each pixel's spread (made here, zero, on the first pass).
    const bool adaptive = plan.adaptive_threshold > 0;
    if (adaptive && state.spread.size() != state.pixels.size())
        state.spread = ZeroedVector<PixelSpread>(state.pixels.size());
    if (!adaptive) state.spread = ZeroedVector<PixelSpread>();
    std::vector<RayStats> per_thread(threads);
    ProgressBar progress(listed * std::max(1, passes - state.passes), options.progress);
    auto progress_of = [&](int x, int y) -> PixelProgress& {
        return state.pixels[size_t(y) * width + x];
    };
    auto spread_of = [&](int x, int y) -> PixelSpread* {
        return state.spread.empty() ? nullptr : &state.spread[size_t(y) * width + x];
    };
    auto tile_active = [&](const TileRect& t) {
        for (int y = t.y0; y < t.y1; ++y)
            for (int x = t.x0; x < t.x1; ++x)
                if (!progress_of(x, y).done) return true;
        return false;
    };
    auto complete = [&] {
        for (int tile : list)
            if (tile_active(tile_rect(tile, tiles_x, width, height))) return false;
        return true;
    };
    while (!complete()) {
        if (options.stop && options.stop()) break;
        if (reach == 0) {
            // A filter that stays inside the pixel (the box, and anything of radius <= 0.5): each
            // pixel sums its own samples in their order, straight into the film, so passes
            // change nothing in the sums.
            for_each_tile_pixel(scene, list, tiles_x, width, height, plan, threads, per_thread,
                                progress, [&](int x, int y, Sampler& sampler, RayStats& local,
                                              const Ray* centre) {
                                    PixelSum& a = film.at(x, y);
                                    sample_pass(scene, plan, batch, state.sample_end, sampler, x,
                                                y, progress_of(x, y), spread_of(x, y), local,
                                                centre, [&](Point2f p, const Color& L) {
                                                    add_sample(a, filter, x, y, p, L);
                                                });
                                });
        } else {
            run_filtered_pass(scene, plan, filter, reach, batch, state.sample_end, film,
                              state.pixels, state.spread, list, tiles_x, threads, per_thread,
                              tile_active, progress);
        }
        ++state.passes;
    }
    progress.finish();
    if (stats)
        for (const RayStats& s : per_thread) stats->add(s);
    return complete();
}

}  // namespace lucent
