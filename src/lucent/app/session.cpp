// SPDX-License-Identifier: MIT
#include "lucent/app/session.h"

#include <cmath>

#include <fmt/format.h>

#include "lucent/core/memory_budget.h"
#include "lucent/render/sppm.h"
#include "lucent/scene/build_scene.h"

namespace lucent {

BuiltScene build_as_rendered(SceneDesc desc, const RenderArgs& args) {
    BuiltScene built;
    apply_render_args(args, desc, &built.warnings);
    check_memory(desc.camera.loc,
                 fmt::format("the film of {}x{} pixels", desc.camera.width, desc.camera.height),
                 film_bytes(desc.camera.width, desc.camera.height));
    built.tone = desc.tonemap;
    built.scene = build_scene(std::move(desc), accel_kind(args.accel));
    built.warnings.insert(built.warnings.end(), built.scene->warnings.begin(),
                          built.scene->warnings.end());
    return built;
}

int render_pass_count(const Scene& scene) {
    const SamplingPlan plan = make_sampling_plan(scene.settings);
    if (plan.estimator->photons) return scene.settings.spp;  // SPPM: a pass an iteration
    const int batch = pass_samples(plan);
    return (plan.max_spp + batch - 1) / batch;
}

bool render_progressively(const Scene& scene, RenderState& state, int threads,
                          const std::function<bool(const RenderState&)>& between_passes) {
    RenderOptions options;
    options.threads = threads;
    bool stopped = false;
    if (make_sampling_plan(scene.settings).estimator->photons) {
        // SPPM's iterations are its passes: asked before iteration i, i are done.
        int asked = 0;
        options.stop = [&] {
            state.passes = asked++;
            return stopped = between_passes(state);
        };
        int done = SppmIntegrator().render_iterations(scene, state.film, options, nullptr);
        state.passes = done;
        if (!stopped) between_passes(state);
        return done == scene.settings.spp;
    }
    options.stop = [&] { return stopped = between_passes(state); };
    bool complete = DistributionIntegrator().render_passes(scene, state, options, nullptr);
    // render_passes asks only before a pass: the last one is reported here.
    if (!stopped) between_passes(state);
    return complete;
}

Film linear_image(const Scene& scene, const RenderState& state, float exposure) {
    Film film = develop(state.film, scene.camera.sensor());
    const float scale = std::exp2(exposure);
    if (scale != 1)
        for (int y = 0; y < film.height(); ++y)
            for (int x = 0; x < film.width(); ++x) {
                Color& c = film.at(x, y);
                c = Color(c.r * scale, c.g * scale, c.b * scale);
            }
    return film;
}

}  // namespace lucent
