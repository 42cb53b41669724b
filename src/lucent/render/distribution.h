// SPDX-License-Identifier: MIT
// Distribution ray tracing (Cook, Porter and Carpenter 1984): many samples per pixel spread over
// the pixel, the lens, the shutter, the area lights and the glossy lobes, combined by a
// reconstruction filter.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "lucent/render/estimator.h"
#include "lucent/render/filter.h"
#include "lucent/render/integrator.h"
#include "lucent/render/ray_observer.h"
#include "lucent/render/sampler.h"

namespace lucent {

struct RenderSettings;

/// How the pixels are sampled, resolved from a scene's RenderSettings.
struct SamplingPlan {
    int spp = 1;
    SamplerKind sampler = SamplerKind::Sobol;
    uint32_t seed = 0;
    Filter filter;
    float adaptive_threshold = 0;  ///< 0: every pixel takes spp samples.
    int max_spp = 1;
    const Estimator* estimator = nullptr;  ///< Never null once made.
};

/// The plan for the settings; throws std::invalid_argument naming a bad sampler, filter or
/// integrator.
SamplingPlan make_sampling_plan(const RenderSettings& settings);

/// How far one pixel has come: the samples it has taken, and done once it needs no more.
struct PixelProgress {
    int32_t taken = 0;
    int32_t done = 0;
};

/// The running mean and variance (Welford) of an adaptive pixel's sample luminances, which
/// adaptive refinement reads. Kept apart from PixelProgress so that the renders that are not
/// adaptive (most) do not carry 24 bytes a pixel they never use.
struct PixelSpread {
    int32_t n = 0;
    double mean = 0, m2 = 0;

    void add(double v) {
        ++n;
        double d = v - mean;
        mean += d / n;
        m2 += d * (v - mean);
    }
    /// Standard error of the mean, relative to the mean (with a floor so that dark pixels do
    /// not ask for endless samples over noise nobody can see).
    double relative_error() const;
};

/// A render between two passes: the film's sums, every pixel's progress and the passes run.
/// This is what a checkpoint saves and what a resumed render continues from.
struct RenderState {
    RenderState(int width, int height) : film(width, height), pixels(size_t(width) * height) {}
    SampleFilm film;
    ZeroedVector<PixelProgress> pixels;
    /// Each pixel's spread in an adaptive render (made by its first pass); empty otherwise.
    ZeroedVector<PixelSpread> spread;
    int passes = 0;
    /// > 0: no pixel takes samples from this index on (a sample range of a farm part, which
    /// starts its pixels' `taken` at the range's first index).
    int32_t sample_end = 0;
    /// True when every pixel is done.
    bool complete() const;
    /// Samples taken over all pixels.
    uint64_t samples() const;
};

/// The edge of the square tiles the image is rendered in, numbered row by row.
inline constexpr int kTileSize = 16;

/// The samples a pass adds to each pixel that is not done: spp / 16 rounded up, so that a render
/// can stop (and be resumed) at about every sixteenth of its samples. Passes never straddle an
/// adaptive batch of spp samples.
int pass_samples(const SamplingPlan& plan);

/// The pixel loop of Lucent: every pixel sample is traced by the scene's estimator (Whitted's
/// recursion, or the path tracer) and splatted through the filter into the pixels around it.
/// With one sample per pixel, the box filter and Whitted's estimator this is Whitted's tracer
/// through the pixel centres, exactly. The samples are taken in passes over the image; the
/// image is the same for any thread count and however often the render is stopped and resumed.
class DistributionIntegrator final : public Integrator {
public:
    void render(const Scene& scene, SampleFilm& film, const RenderOptions& options,
                RayStats* stats) const override;
    /// Runs passes on `state` until every pixel of options.tiles (all tiles by default) is done
    /// or, between two passes, options.stop() asks to stop; true if those tiles are complete.
    bool render_passes(const Scene& scene, RenderState& state, const RenderOptions& options,
                       RayStats* stats) const;
    /// True when render_passes would finish each pixel in one go: one pass (one sample per
    /// pixel, not adaptive) through a filter that stays inside the pixel. Nothing then needs
    /// a pixel's sums once its samples are in, and render_finished_pixels applies.
    static bool finishes_pixels_at_once(const Scene& scene);
    /// For such a scene, the image render_passes and SampleFilm::develop give, bit for bit
    /// (before the sensor's response), each pixel developed as soon as it is sampled: the 64
    /// bytes of sums and 8 of progress a pixel are never made. All tiles; options.stop and
    /// options.tiles are not consulted.
    Film render_finished_pixels(const Scene& scene, const RenderOptions& options,
                                RayStats* stats) const;
};

/// The eye ray of sample `index` of pixel (x, y) and its image position (pixels); the sampler is
/// restarted for it and left at the first dimension the estimator draws. `centre`, where given,
/// is that ray already made: one sample a pixel (through its centre) and a camera with neither
/// lens nor shutter (Camera::generate_centre_rays).
Ray pixel_sample_ray(const Scene& scene, const SamplingPlan& plan, Sampler& sampler, int x,
                     int y, int index, Point2f* film_position, const Ray* centre = nullptr);

/// The image position (pixels) and radiance of sample `index` of pixel (x, y); the sampler is
/// restarted for it. An observer, if given, hears the sample's whole ray tree; `centre` is as
/// for pixel_sample_ray.
Color trace_pixel_sample(const Scene& scene, const SamplingPlan& plan, Sampler& sampler, int x,
                         int y, int index, Point2f* film_position, RayStats& stats,
                         RayObserver* observer = nullptr, const Ray* centre = nullptr);

/// The value DistributionIntegrator::render gives pixel (x, y), bit for bit: the samples of
/// every pixel within the filter's reach (the sums are exact, so their order does not matter).
/// For `lucent explain`.
Color render_one_pixel(const Scene& scene, int x, int y, RayStats& stats);

}  // namespace lucent
