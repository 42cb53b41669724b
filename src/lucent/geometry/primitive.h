// SPDX-License-Identifier: MIT
// The small types every shape shares: the kind tag, a packed reference, and the hit records.
#pragma once

#include <cstdint>

#include "lucent/core/math.h"
#include "lucent/core/vector.h"

namespace lucent {

/// The closed set of shapes; a reference carries this tag and a switch dispatches on it.
enum class PrimKind : uint32_t {
    Sphere = 0,
    Plane,
    Polygon,
    Triangle,
    Cone,
    Disk,
    MovingSphere,
    Count  ///< At most 16 kinds: PrimRef keeps the kind in 4 bits.
};
static_assert(static_cast<uint32_t>(PrimKind::Count) <= 16, "PrimRef's kind tag has 4 bits");

/// A shape by kind and index into the array of that kind (as a BVH leaf stores it).
struct PrimRef {
    uint32_t kind : 4;
    uint32_t index : 28;
};

inline PrimRef make_prim_ref(PrimKind kind, uint32_t index) {
    return PrimRef{static_cast<uint32_t>(kind), index};
}
inline PrimKind kind_of(PrimRef ref) { return static_cast<PrimKind>(ref.kind); }

/// The closest hit found so far during traversal: just enough to finish the surface later.
struct PrimHit {
    float t = kInfinity;
    PrimRef prim{0, 0};    ///< For triangles, the index is the triangle's within its mesh.
    uint32_t instance = 0; ///< The mesh instance of a triangle hit.
    float b1 = 0, b2 = 0;  ///< Barycentric weights of a triangle's second and third vertex.
};

/// Everything shading needs about a hit, computed once for the closest hit.
struct SurfaceHit {
    float t = kInfinity;
    Point3f p;        ///< The hit point, refined onto the surface where the shape allows.
    Normal3f ng;      ///< Unit geometric normal, on the side of the shape's outward orientation.
    Normal3f ns;      ///< Unit shading normal (interpolated on patches), same side as ng.
    float p_error = 0;  ///< Bound on the error of p: spawned rays start this far off the surface.
    bool front_face = true;  ///< The ray arrived on the side ng points to.
    int material = 0;
    PrimRef prim{0, 0};
    uint32_t instance = 0;
    float b1 = 0, b2 = 0;  ///< Triangle barycentrics, for uv and vertex attributes.
    float time = 0;        ///< The ray's scene time: where moving shapes were when it hit.
};

/// Bound on the rounding error of a point of magnitude `scale`, with a safety margin: a few
/// dozen float ulps relative to the coordinates involved, never a fixed world-space epsilon.
inline float point_error(float scale) { return 64.0f * kFloatEpsilon * scale; }

}  // namespace lucent
