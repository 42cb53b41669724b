// SPDX-License-Identifier: MIT
// Distribution ray tracing (Cook, Porter and Carpenter 1984): many samples per pixel spread over
// the pixel, the lens, the shutter, the area lights and the glossy lobes, combined by a
// reconstruction filter.
#pragma once

#include <string>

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

/// The pixel loop of Lucent: every pixel sample is traced by the scene's estimator (Whitted's
/// recursion, or the path tracer) and splatted through the filter into the pixels around it.
/// With one sample per pixel, the box filter and Whitted's estimator this is Whitted's tracer
/// through the pixel centres, exactly.
class DistributionIntegrator final : public Integrator {
public:
    void render(const Scene& scene, SampleFilm& film, const RenderOptions& options,
                RayStats* stats) const override;
};

/// The image position (pixels) and radiance of sample `index` of pixel (x, y); the sampler is
/// restarted for it. An observer, if given, hears the sample's whole ray tree.
Color trace_pixel_sample(const Scene& scene, const SamplingPlan& plan, Sampler& sampler, int x,
                         int y, int index, Point2f* film_position, RayStats& stats,
                         RayObserver* observer = nullptr);

/// The value DistributionIntegrator::render gives pixel (x, y), bit for bit: the samples of
/// every pixel within the filter's reach, accumulated in the render's order. For `lucent explain`.
Color render_one_pixel(const Scene& scene, int x, int y, RayStats& stats);

}  // namespace lucent
