// SPDX-License-Identifier: MIT
// The per-sample estimators of the radiance along an eye ray, picked by name from one table:
// the pixel loop, explain, the debug images and the benchmarks all go through it.
#pragma once

#include <string>

#include "lucent/core/color.h"
#include "lucent/core/ray.h"
#include "lucent/render/integrator.h"
#include "lucent/render/ray_observer.h"

namespace lucent {

class Sampler;

/// The radiance arriving along the eye ray `ray` (pbrt's RayIntegrator::Li, Nori's
/// Integrator::Li); random numbers come from the sampler, already started for the sample.
using LiFunction = Color (*)(const Scene& scene, const Ray& ray, Sampler& sampler, RayStats& stats,
                             RayObserver* observer);

/// One row of the estimator table.
struct Estimator {
    const char* name;         ///< As `--integrator` and `render: integrator:` spell it.
    const char* description;  ///< One line for --help and the docs.
    LiFunction li;
    /// The pixel loop gives only the eye pass: the image needs SppmIntegrator's photons.
    bool photons = false;
};

/// The estimator of this name ("whitted", "path"); nullptr if there is none.
const Estimator* find_estimator(const std::string& name);
/// The estimator of scenes that name none: Whitted's recursion.
const Estimator& default_estimator();
/// The known names, comma-separated, for error messages.
std::string estimator_names();

}  // namespace lucent
