// SPDX-License-Identifier: MIT
// A ray: origin, unit direction, the open interval (t_min, t_max) in which hits count, and a time.
#pragma once

#include "lucent/core/math.h"
#include "lucent/core/vector.h"

namespace lucent {

/// Semi-infinite line o + t d; intersection routines accept hits with t_min < t < t_max.
struct Ray {
    Point3f o;
    Vector3f d;  ///< Unit length: intersection routines rely on it (t is a distance).
    float t_min = 0.0f;
    float t_max = kInfinity;
    /// Scene time: moving objects are at their `transform` at 0 and `transform_end` at 1
    /// (clamped outside [0, 1]); camera rays carry a time within the shutter.
    float time = 0.0f;

    Point3f at(float t) const { return o + d * t; }
};

}  // namespace lucent
