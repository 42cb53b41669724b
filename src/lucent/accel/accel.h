// SPDX-License-Identifier: MIT
// The interface between shading and ray-object intersection; a BVH or Embree implements it.
#pragma once

#include <memory>

#include "lucent/core/ray.h"
#include "lucent/geometry/primitive.h"
#include "lucent/geometry/shape_set.h"

namespace lucent {

/// The leaf that last blocked a shadow ray towards one light. The next shadow ray to that light
/// leaves from a nearby point and is most often blocked by the same shapes: testing them first
/// ends it without a traversal (Haines and Greenberg's shadow cache, 1986). Only the
/// accelerator that filled it reads it.
struct ShadowCache {
    const void* owner = nullptr;
    uint32_t tree = 0, offset = 0, count = 0;
};

/// Finds the closest hit or any hit of a ray among the scene's shapes. One virtual call per
/// ray; implementations must not allocate or throw while tracing.
class Accel {
public:
    virtual ~Accel() = default;
    /// Closest hit in (ray.t_min, ray.t_max); fills hit and returns true if there is one.
    virtual bool intersect(const Ray& ray, PrimHit* hit) const = 0;
    /// True if anything lies in (ray.t_min, ray.t_max); may stop at the first hit found.
    virtual bool occluded(const Ray& ray) const = 0;
    /// occluded, testing first what the cache remembers and remembering what blocks this ray.
    /// The answer is occluded's: the cache changes only how soon it is found.
    virtual bool occluded_cached(const Ray& ray, ShadowCache* cache) const {
        (void)cache;
        return occluded(ray);
    }
};

/// Tests every shape in turn: the reference the faster accelerators are checked against.
class LinearAccel final : public Accel {
public:
    explicit LinearAccel(const ShapeSet& shapes);
    bool intersect(const Ray& ray, PrimHit* hit) const override;
    bool occluded(const Ray& ray) const override;

private:
    const ShapeSet& m_shapes;
};

}  // namespace lucent
