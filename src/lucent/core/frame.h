// SPDX-License-Identifier: MIT
// An orthonormal frame: the local shading space of BSDFs, +z along the normal.
#pragma once

#include "lucent/core/vector.h"

namespace lucent {

struct Frame {
    Vector3f s{1, 0, 0}, t{0, 1, 0}, n{0, 0, 1};

    /// A frame about the unit vector n (any tangents).
    static Frame from_z(const Vector3f& n) {
        Frame f;
        f.n = n;
        coordinate_system(n, &f.s, &f.t);
        return f;
    }
    /// A frame about unit n whose s follows the tangent direction `dpdu` (made orthogonal to n).
    static Frame from_z_and_tangent(const Vector3f& n, const Vector3f& dpdu) {
        Vector3f s = dpdu - n * dot(n, dpdu);
        float len = length(s);
        if (!(len > 1e-6f)) return from_z(n);
        Frame f;
        f.n = n;
        f.s = s / len;
        f.t = cross(n, f.s);
        return f;
    }
    Vector3f to_local(const Vector3f& v) const { return {dot(v, s), dot(v, t), dot(v, n)}; }
    Vector3f from_local(const Vector3f& v) const { return s * v.x + t * v.y + n * v.z; }
};

}  // namespace lucent
