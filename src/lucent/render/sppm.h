// SPDX-License-Identifier: MIT
// Stochastic progressive photon mapping (Hachisuka and Jensen 2009): eye paths to their first
// non-specular hit, photons from the lights gathered there within a shrinking radius. It finds
// the caustics (light -> specular -> diffuse -> eye) that eye paths alone cannot.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "lucent/core/color.h"
#include "lucent/core/ray.h"
#include "lucent/render/integrator.h"
#include "lucent/render/ray_observer.h"

namespace lucent {

class Sampler;

/// An SPPM render's settings, resolved against the scene.
struct SppmPlan {
    int iterations = 1;     ///< settings.spp.
    int photons = 1;        ///< Per iteration.
    float alpha = 2.0f / 3;  ///< The share of new photons each iteration keeps.
    float radius = 1;       ///< The initial gathering radius (scene units).
};

/// The initial radius of scenes that give none: 4 pixels' worth of a view of the whole scene.
float default_sppm_radius(const Scene& scene);

/// The plan for the scene's settings; throws std::invalid_argument for alpha outside (0, 1), a
/// radius or photon count that is not positive, or a scene that sends no light.
SppmPlan make_sppm_plan(const Scene& scene);

/// A photon arriving at a surface that is not purely specular.
struct PhotonHit {
    int light = 0;  ///< Its light's index in scene.light_choice (the environment's is last).
    /// Segments before this one: 0 for light straight from the light (next-event estimation's).
    int depth = 0;
    bool specular_only = true;  ///< Only specular bounces so far: a caustic photon when depth > 0.
    Point3f p;
    Vector3f ng;  ///< The surface's geometric normal (unit), turned to wi's side if opaque.
    Vector3f wi;  ///< Unit, towards where the photon came from.
    Color power;  ///< Watts: a pass's sum over its photons, divided by their number, is power.
};

/// Traces photons [0, count) of iteration `iteration` on `threads` threads, calling
/// landing(hit, thread) at every non-specular surface each one reaches. Photon i's random
/// numbers depend only on (seed, iteration, i). emitted, if given, receives the number of
/// photons each entry of scene.light_choice sent.
void trace_photons(const Scene& scene, int iteration, int count, int threads,
                   const std::function<void(const PhotonHit& hit, int thread)>& landing,
                   std::vector<RayStats>& per_thread, std::vector<uint64_t>* emitted = nullptr);

/// One pixel's progressive estimate.
struct SppmPixel {
    float radius = 0;
    float photons = 0;  ///< N: the photons the estimate keeps.
    Color flux;         ///< tau: their flux times the BSDF and the eye path's throughput.
    Color direct;       ///< The eye passes' light (emission, next-event estimation), summed.
    int64_t last_photons = 0;  ///< M of the last iteration.
};

/// The progressive rule for m new photons of flux phi (already times BSDF and throughput):
/// N' = N + alpha m, r' = r sqrt(N' / (N + m)), tau' = (tau + phi) (r' / r)^2.
void sppm_update(SppmPixel& pixel, int64_t m, const Color& phi, float alpha);

/// The eye pass of one sample: the light it sees by emission and by next-event estimation at
/// its first non-specular hit. For the estimator table (explain, the debug images).
Color trace_sppm_eye(const Scene& scene, const Ray& ray, Sampler& sampler, RayStats& stats,
                     RayObserver* observer);

/// The SPPM integrator: settings.spp iterations of one eye sample a pixel and settings.photons
/// photons. The image is the same for any thread count.
class SppmIntegrator final : public Integrator {
public:
    void render(const Scene& scene, SampleFilm& film, const RenderOptions& options,
                RayStats* stats) const override;
    /// render(), which options.stop() may end between iterations: the film then holds the
    /// estimate of the iterations done, which are returned.
    int render_iterations(const Scene& scene, SampleFilm& film, const RenderOptions& options,
                          RayStats* stats) const;
    /// Heard after each iteration's update (tests): the iteration and every pixel's state.
    std::function<void(int iteration, const std::vector<SppmPixel>& pixels)> on_iteration;
};

}  // namespace lucent
