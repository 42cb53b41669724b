// SPDX-License-Identifier: MIT
// The table of estimators.
#include "lucent/render/estimator.h"

#include "lucent/render/path.h"
#include "lucent/render/sppm.h"
#include "lucent/render/whitted.h"

namespace lucent {
namespace {

Color whitted_li(const Scene& scene, const Ray& ray, Sampler& sampler, RayStats& stats,
                 RayObserver* observer) {
    return trace_whitted(scene, ray, 1, Color(1), sampler, stats, observer);
}

// The first row is the default.
const Estimator kEstimators[] = {
    {"whitted", "Whitted's recursion: local Phong light, mirror and refracted rays", whitted_li},
    {"path", "Path tracing: the rendering equation, with light sampling and MIS", trace_path},
    {"sppm", "Stochastic progressive photon mapping: caustics, from photons of every light",
     trace_sppm_eye, true},
};

}  // namespace

const Estimator* find_estimator(const std::string& name) {
    for (const Estimator& e : kEstimators)
        if (name == e.name) return &e;
    return nullptr;
}

const Estimator& default_estimator() { return kEstimators[0]; }

std::string estimator_names() {
    std::string names;
    for (const Estimator& e : kEstimators) {
        if (!names.empty()) names += ", ";
        names += e.name;
    }
    return names;
}

}  // namespace lucent
