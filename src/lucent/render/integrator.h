// SPDX-License-Identifier: MIT
// The interface of a rendering algorithm, and the counters every render reports.
#pragma once

#include <cstdint>

#include "lucent/render/film.h"

namespace lucent {

struct Scene;

/// Rays traced, by kind (the quantities SPD's statistics table reports).
struct RayStats {
    uint64_t camera = 0;
    uint64_t camera_hits = 0;
    uint64_t shadow = 0;
    uint64_t shadow_blocked = 0;
    uint64_t reflected = 0;
    uint64_t refracted = 0;
    uint64_t sample_dimensions = 0;  ///< Random numbers drawn from the sampler, all samples.

    void add(const RayStats& o) {
        camera += o.camera;
        camera_hits += o.camera_hits;
        shadow += o.shadow;
        shadow_blocked += o.shadow_blocked;
        reflected += o.reflected;
        refracted += o.refracted;
        sample_dimensions += o.sample_dimensions;
    }
    uint64_t total() const { return camera + shadow + reflected + refracted; }
};

struct RenderOptions {
    int threads = 1;
    bool progress = false;  ///< Draw a progress bar with ETA on stderr.
};

/// A rendering algorithm: fills every pixel of the film from the scene.
class Integrator {
public:
    virtual ~Integrator() = default;
    virtual void render(const Scene& scene, Film& film, const RenderOptions& options,
                        RayStats* stats) const = 0;
};

}  // namespace lucent
