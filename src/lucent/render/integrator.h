// SPDX-License-Identifier: MIT
// The interface of a rendering algorithm, and the counters every render reports.
#pragma once

#include <algorithm>
#include <cstdint>
#include <functional>
#include <vector>

#include "lucent/render/film.h"

namespace lucent {

struct Scene;

/// Samples that cannot be right: NaN and infinite ones are dropped, negative ones kept.
enum class SampleProblem { NaN = 0, Infinite, Negative };

/// Path lengths the report tells apart; longer paths share the last bin.
inline constexpr int kPathLengthBins = 17;

/// Rays traced, by kind (the quantities SPD's statistics table reports), and broken samples.
struct alignas(64) RayStats {  // a cache line of its own: one per thread, counted per ray
    uint64_t camera = 0;
    uint64_t camera_hits = 0;
    uint64_t shadow = 0;
    uint64_t shadow_blocked = 0;
    uint64_t reflected = 0;
    uint64_t refracted = 0;
    uint64_t photons = 0;      ///< SPPM: photons that left a light.
    uint64_t photon_rays = 0;  ///< SPPM: the segments they were traced along.
    uint64_t sample_dimensions = 0;  ///< Random numbers drawn from the sampler, all samples.
    /// Path tracing: paths by their number of segments (bin 0 unused), and those that Russian
    /// roulette ended.
    uint64_t path_length[kPathLengthBins] = {};
    uint64_t roulette_ends = 0;
    uint64_t problems[3] = {0, 0, 0};  ///< Samples by SampleProblem.
    /// The first pixel (in scan order) with each problem, as y * 2^32 + x; ~0 for none.
    uint64_t first_problem_pixel[3] = {~uint64_t(0), ~uint64_t(0), ~uint64_t(0)};

    void note_sample_problem(SampleProblem p, int x, int y) {
        int i = static_cast<int>(p);
        ++problems[i];
        uint64_t key = (uint64_t(uint32_t(y)) << 32) | uint32_t(x);
        if (key < first_problem_pixel[i]) first_problem_pixel[i] = key;
    }

    void add(const RayStats& o) {
        camera += o.camera;
        camera_hits += o.camera_hits;
        shadow += o.shadow;
        shadow_blocked += o.shadow_blocked;
        reflected += o.reflected;
        refracted += o.refracted;
        photons += o.photons;
        photon_rays += o.photon_rays;
        sample_dimensions += o.sample_dimensions;
        for (int i = 0; i < kPathLengthBins; ++i) path_length[i] += o.path_length[i];
        roulette_ends += o.roulette_ends;
        for (int i = 0; i < 3; ++i) {
            problems[i] += o.problems[i];
            first_problem_pixel[i] = std::min(first_problem_pixel[i], o.first_problem_pixel[i]);
        }
    }
    uint64_t total() const { return camera + shadow + reflected + refracted + photon_rays; }
};

struct RenderOptions {
    int threads = 1;
    bool progress = false;  ///< Draw a progress bar with ETA on stderr.
    /// Asked between passes: true ends the render there (an interrupt, a time limit).
    std::function<bool()> stop;
    /// Render only these tiles (render/distribution.h's numbering); empty: all of them.
    std::vector<int> tiles;
};

/// A rendering algorithm: fills the sums of every pixel of the film from the scene.
class Integrator {
public:
    virtual ~Integrator() = default;
    virtual void render(const Scene& scene, SampleFilm& film, const RenderOptions& options,
                        RayStats* stats) const = 0;
    /// Renders and develops the image.
    Film render_image(const Scene& scene, const RenderOptions& options, RayStats* stats) const;
};

}  // namespace lucent
