// SPDX-License-Identifier: MIT
// Intel Embree 3 behind the Accel interface: the reference that Lucent's BVH is measured and
// checked against (--accel embree). Only built with LUCENT_WITH_EMBREE.
#pragma once

#include <cstddef>
#include <memory>

#include "lucent/accel/accel.h"

namespace lucent {

/// True if this build has the Embree backend.
bool embree_available();

class EmbreeAccel final : public Accel {
public:
    /// Meshes become Embree triangle meshes (moving ones instances with two time steps) and
    /// spheres Embree spheres; polygons, cones, disks and moving spheres are user geometry
    /// calling Lucent's own tests. Planes are tested outside Embree. `robust` builds the
    /// scenes with RTC_SCENE_FLAG_ROBUST, Embree's robust mode (Lucent's test is always
    /// watertight).
    explicit EmbreeAccel(const ShapeSet& shapes, int threads = 0, bool robust = false);
    ~EmbreeAccel() override;
    bool intersect(const Ray& ray, PrimHit* hit) const override;
    bool occluded(const Ray& ray) const override;

    /// Bytes Embree allocated for the scene (its memory monitor).
    size_t bytes() const;

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

}  // namespace lucent
