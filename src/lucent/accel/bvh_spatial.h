// SPDX-License-Identifier: MIT
// Spatial-split BVH construction (Stich, Friedrich and Dietrich 2009, "SBVH"): where the best
// object split leaves the two children overlapping, the builder also tries splitting space at
// a plane, so that a primitive crossing it is referenced from both sides with the box of each
// part. Long or diagonal triangles then stop inflating their nodes, at the price of more
// references; a budget bounds how many.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "lucent/accel/bvh_build.h"
#include "lucent/core/bounds.h"
#include "lucent/core/vector.h"

namespace lucent {

struct SpatialSettings {
    /// Spatial splits are tried only where the object split's children overlap by more than
    /// this fraction of the root's surface area (Stich et al.'s alpha). Measured on the bunny
    /// alone and with large triangles among it: 1e-3 builds 1.7 times faster than the paper's
    /// 1e-5 and traces as fast.
    float min_overlap = 1e-3f;
    /// At most this many extra references per primitive (0.25: a quarter more), shared out
    /// down the tree in proportion to each subtree's references, so that the tree does not
    /// depend on which thread builds what.
    float max_growth = 0.25f;
};

/// Splits one reference at the plane x[axis] = pos: the boxes of the primitive's parts on each
/// side, each within `box`, the reference's current box (empty when no part is on that side).
using SplitReferenceFn =
    std::function<void(uint32_t id, const Bounds3f& box, int axis, float pos, Bounds3f* left,
                       Bounds3f* right)>;

/// Builds the binary tree as build_binary_bvh does, but with spatial splits as well as object
/// splits. On return `prims` holds the references, leaf after leaf; a primitive may appear in
/// several leaves, always with its own id.
std::vector<BinaryNode> build_spatial_bvh(BuildPrims& prims, const BuildSettings& settings,
                                          const SpatialSettings& spatial,
                                          const SplitReferenceFn& split);

/// The parts of triangle (a, b, c) within `box` on each side of the plane x[axis] = pos,
/// conservatively: the boxes are widened by a few ulps against rounding of the clip points.
void split_triangle_bounds(const Point3f& a, const Point3f& b, const Point3f& c,
                           const Bounds3f& box, int axis, float pos, Bounds3f* left,
                           Bounds3f* right);

}  // namespace lucent
