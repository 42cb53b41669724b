// SPDX-License-Identifier: MIT
// Binned SAH construction of a binary BVH (Wald 2007), with subtrees built in parallel, and its
// collapse into the 8-wide nodes that traversal uses.
#pragma once

#include <cstdint>
#include <vector>

#include "lucent/accel/bvh_node.h"
#include "lucent/core/bounds.h"
#include "lucent/core/huge_page_allocator.h"

namespace lucent {

/// What the builder sees of one primitive: its box as two 4-lane arrays (the fourth lane is
/// padding), so that the binning loops compile to one SIMD min and max each.
struct alignas(16) BuildPrim {
    float lo[4] = {0, 0, 0, 0};
    float hi[4] = {0, 0, 0, 0};
    uint32_t id = 0;  ///< The caller's index of the primitive.

    BuildPrim() = default;
    BuildPrim(const Bounds3f& b, uint32_t id_)
        : lo{b.min.x, b.min.y, b.min.z, 0}, hi{b.max.x, b.max.y, b.max.z, 0}, id(id_) {}
};

/// Below this depth the SAH decides; deeper, object-median splits bound the depth by log2(n),
/// so traversal stacks never overflow whatever the input (both builders).
inline constexpr int kMaxSahDepth = 48;
/// Subtrees with more primitives than this are handed to another thread (both builders).
inline constexpr uint32_t kParallelThreshold = 16384;

struct BuildSettings {
    int max_leaf_size = 4;    ///< Upper bound on primitives per leaf (at most 15 * leaf_block).
    int leaf_block = 1;       ///< Leaves are tested in blocks of this many (4 for Triangle4).
    float traversal_cost = 1; ///< Cost of visiting a node, relative to testing one block.
    int threads = 1;
};

/// One node of the binary tree: a leaf holds prims[first, first + count).
struct BinaryNode {
    Bounds3f bounds;
    uint32_t first = 0;  ///< Leaf: first primitive. Inner: index of the left child.
    uint32_t right = 0;  ///< Inner: index of the right child.
    uint32_t count = 0;  ///< 0 for inner nodes.
};

/// Builds the binary tree over prims, reordering prims so that every leaf is a range. The root
/// is node 0. Empty input gives an empty vector.
using BuildPrims = std::vector<BuildPrim, HugePageAllocator<BuildPrim>>;

std::vector<BinaryNode> build_binary_bvh(BuildPrims& prims, const BuildSettings& settings);

/// Collapses a binary tree into the 8-wide tree of least SAH cost that keeps its subtrees
/// (Ylitie, Karras and Laine 2017, section 3.1): each node is a leaf, a wide node, or opened into
/// its children's slots, chosen bottom-up by dynamic programming; a subtree of at most
/// max_leaf_size primitives may become one leaf. Costs as the binary builder counts them.
/// make_leaf(first, count) turns prims[first, first + count) into a leaf reference. Measured
/// against opening the child of largest area first until a node has eight: rays 3-7% faster on
/// meshes, 5-10% on cylinders, the same on spheres (docs/performance.md).
template <typename MakeLeaf>
WideBvh collapse_to_wide(const std::vector<BinaryNode>& binary, const BuildSettings& settings,
                         MakeLeaf&& make_leaf);

}  // namespace lucent

#include "lucent/accel/bvh_collapse.inl"
