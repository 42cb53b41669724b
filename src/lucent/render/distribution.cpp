// SPDX-License-Identifier: MIT
// Samples per pixel, adaptive refinement, filtered splatting and a merge in a fixed order, so
// that the image does not depend on the number of threads.
#include "lucent/render/distribution.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <vector>

#include "lucent/core/parallel.h"
#include "lucent/render/progress.h"
#include "lucent/scene/scene.h"

namespace lucent {
namespace {

constexpr int kTileSize = 16;

// Adds the sample at image position p with the filter's weight for pixel (x, y).
inline void add_sample(PixelSum& pixel, const FilterTable& filter, int x, int y, Point2f p,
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

// Running mean and variance of a pixel's sample luminance (Welford), for adaptive refinement.
struct Spread {
    int n = 0;
    double mean = 0, m2 = 0;
    void add(double v) {
        ++n;
        double d = v - mean;
        mean += d / n;
        m2 += d * (v - mean);
    }
    // Standard error of the mean, relative to the mean (with a floor so that dark pixels do
    // not ask for endless samples over noise nobody can see).
    double relative_error() const {
        if (n < 2) return 0;
        double variance = m2 / (n - 1);
        return std::sqrt(variance / n) / std::max(mean, 0.05);
    }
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

Color trace_pixel_sample(const Scene& scene, const SamplingPlan& plan, Sampler& sampler, int x,
                         int y, int index, Point2f* film_position, RayStats& stats,
                         RayObserver* observer) {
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
    Ray ray = scene.camera.generate_ray(film, lens, u_time);
    ++stats.camera;
    if (observer) observer->begin_ray(RayKind::Camera, ray, 1, Color(1));
    Color L = plan.estimator->li(scene, ray, sampler, stats, observer);
    if (observer) observer->end_ray(L);
    stats.sample_dimensions += sampler.dimension() - (scene.camera.has_lens() ? 0 : 2) -
                               (scene.camera.has_shutter() ? 0 : 1);
    return L;
}

namespace {

// Traces every sample of pixel (x, y), adaptive batches included, and hands each finite one to
// splat(film_position, radiance) in order. Broken samples (NaN, infinite) are counted in stats
// with their pixel and dropped; negative ones are counted and kept.
template <typename Splat>
void sample_pixel(const Scene& scene, const SamplingPlan& plan, Sampler& sampler, int x, int y,
                  RayStats& stats, Splat&& splat) {
    Spread spread;
    int taken = 0;
    // Batches of spp samples; after each, a pixel whose samples disagree by more than the
    // threshold takes another batch, up to max_spp.
    do {
        for (int i = 0; i < plan.spp; ++i) {
            Point2f p;
            Color L = trace_pixel_sample(scene, plan, sampler, x, y, taken + i, &p, stats);
            if (!is_finite(L)) {
                bool nan = std::isnan(L.r) || std::isnan(L.g) || std::isnan(L.b);
                stats.note_sample_problem(nan ? SampleProblem::NaN : SampleProblem::Infinite,
                                          x, y);
                continue;  // a broken sample must not spoil the image
            }
            if (L.r < 0 || L.g < 0 || L.b < 0) stats.note_sample_problem(SampleProblem::Negative, x, y);
            splat(p, L);
            if (plan.adaptive_threshold > 0) spread.add(luminance(L));
        }
        taken += plan.spp;
    } while (plan.adaptive_threshold > 0 && taken + plan.spp <= plan.max_spp &&
             spread.relative_error() > plan.adaptive_threshold);
}

// How many pixels beyond its own a sample can reach.
int filter_reach(const FilterTable& filter) {
    return std::max(0, static_cast<int>(std::ceil(filter.radius() - 0.5f)));
}

}  // namespace

Color render_one_pixel(const Scene& scene, int px, int py, RayStats& stats) {
    const SamplingPlan plan = make_sampling_plan(scene.settings);
    const FilterTable filter(plan.filter);
    const int reach = filter_reach(filter);
    const int width = scene.camera.width(), height = scene.camera.height();
    const int tiles_x = (width + kTileSize - 1) / kTileSize;
    const int tiles_y = (height + kTileSize - 1) / kTileSize;
    Sampler sampler(plan.sampler, plan.spp, plan.seed);
    // The render's order exactly: tiles in order, each summed on its own, then added in.
    PixelSum total;
    for (int tile = 0; tile < tiles_x * tiles_y; ++tile) {
        TileRect t = tile_rect(tile, tiles_x, width, height);
        if (t.x1 + reach <= px || t.x0 - reach > px || t.y1 + reach <= py || t.y0 - reach > py)
            continue;
        PixelSum in_tile;
        for (int y = std::max(t.y0, py - reach); y < std::min(t.y1, py + reach + 1); ++y)
            for (int x = std::max(t.x0, px - reach); x < std::min(t.x1, px + reach + 1); ++x)
                sample_pixel(scene, plan, sampler, x, y, stats, [&](Point2f p, const Color& L) {
                    add_sample(in_tile, filter, px, py, p, L);
                });
        total.add(in_tile);
    }
    return total.value();
}

Film Integrator::render_image(const Scene& scene, const RenderOptions& options,
                              RayStats* stats) const {
    SampleFilm sums(scene.camera.width(), scene.camera.height());
    render(scene, sums, options, stats);
    Film image = sums.develop();
    expose(scene.camera, image);
    return image;
}

void DistributionIntegrator::render(const Scene& scene, SampleFilm& film,
                                    const RenderOptions& options, RayStats* stats) const {
    const SamplingPlan plan = make_sampling_plan(scene.settings);
    const FilterTable filter(plan.filter);
    const int reach = filter_reach(filter);
    const int width = film.width(), height = film.height();
    const int tiles_x = (width + kTileSize - 1) / kTileSize;
    const int tiles_y = (height + kTileSize - 1) / kTileSize;
    const int tiles = tiles_x * tiles_y;
    const int threads = std::max(1, options.threads);

    std::vector<RayStats> per_thread(threads);
    ProgressBar progress(tiles, options.progress);
    if (reach == 0) {
        // A filter that stays inside the pixel (the box, and anything of radius <= 0.5): each
        // pixel is its own samples' mean, written directly. The sums are those of the general
        // path below, in the same order, so the result is the same to the bit.
        parallel_for(tiles, threads, [&](int tile, int thread) {
            RayStats& local = per_thread[thread];
            Sampler sampler(plan.sampler, plan.spp, plan.seed);
            TileRect t = tile_rect(tile, tiles_x, width, height);
            for (int y = t.y0; y < t.y1; ++y)
                for (int x = t.x0; x < t.x1; ++x) {
                    PixelSum& a = film.at(x, y);
                    a = PixelSum();
                    sample_pixel(scene, plan, sampler, x, y, local, [&](Point2f p, const Color& L) {
                        add_sample(a, filter, x, y, p, L);
                    });
                }
            progress.tick();
        });
        progress.finish();
        if (stats)
            for (const RayStats& s : per_thread) stats->add(s);
        return;
    }

    // Sums for the whole image. Tiles are merged into it strictly in tile order, whichever
    // thread finishes first, so every pixel adds its overlapping contributions in one order.
    film = SampleFilm(width, height);
    std::vector<std::unique_ptr<TileBuffer>> finished(tiles);
    int next_to_merge = 0;
    std::mutex merge_mutex;
    auto merge = [&](const TileBuffer& b) {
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
        Sampler sampler(plan.sampler, plan.spp, plan.seed);
        TileRect t = tile_rect(tile, tiles_x, width, height);
        auto buffer = std::make_unique<TileBuffer>();
        buffer->x0 = t.x0 - reach;
        buffer->y0 = t.y0 - reach;
        buffer->size = kTileSize + 2 * reach;
        buffer->pixels.resize(size_t(buffer->size) * buffer->size);

        auto splat = [&](Point2f p, const Color& L) {
            // Pixels whose centres lie within the radius: x + 0.5 - p.x in (-radius, radius].
            int px0 = static_cast<int>(std::floor(p.x - 0.5f - filter.radius()));
            int px1 = static_cast<int>(std::ceil(p.x - 0.5f + filter.radius()));
            int py0 = static_cast<int>(std::floor(p.y - 0.5f - filter.radius()));
            int py1 = static_cast<int>(std::ceil(p.y - 0.5f + filter.radius()));
            px0 = std::max(px0, buffer->x0);
            py0 = std::max(py0, buffer->y0);
            px1 = std::min(px1, buffer->x0 + buffer->size - 1);
            py1 = std::min(py1, buffer->y0 + buffer->size - 1);
            for (int y = py0; y <= py1; ++y) {
                float wy = filter.evaluate_1d(y + 0.5f - p.y);
                if (wy == 0) continue;
                for (int x = px0; x <= px1; ++x) {
                    float w = wy * filter.evaluate_1d(x + 0.5f - p.x);
                    if (w == 0) continue;
                    buffer->pixels[size_t(y - buffer->y0) * buffer->size + (x - buffer->x0)].add(L, w);
                }
            }
        };

        for (int y = t.y0; y < t.y1; ++y)
            for (int x = t.x0; x < t.x1; ++x) sample_pixel(scene, plan, sampler, x, y, local, splat);

        std::lock_guard lock(merge_mutex);
        finished[tile] = std::move(buffer);
        while (next_to_merge < tiles && finished[next_to_merge]) {
            merge(*finished[next_to_merge]);
            finished[next_to_merge].reset();
            ++next_to_merge;
        }
        progress.tick();
    });
    progress.finish();

    if (stats)
        for (const RayStats& s : per_thread) stats->add(s);
}

}  // namespace lucent
