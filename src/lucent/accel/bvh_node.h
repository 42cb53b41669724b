// SPDX-License-Identifier: MIT
// The 8-wide BVH node: child boxes stored as structure of arrays so one AVX instruction tests
// all eight (Embree's BVH8 layout).
#pragma once

#include <cstdint>
#include <vector>

#include "lucent/core/bounds.h"
#include "lucent/core/huge_page_allocator.h"

namespace lucent {

inline constexpr int kBvhWidth = 8;

/// A child reference: an inner node index, a leaf (flag, count, offset) or empty.
using NodeRef = uint32_t;
inline constexpr NodeRef kEmptyRef = 0xFFFFFFFFu;
inline constexpr NodeRef kLeafFlag = 0x80000000u;
inline constexpr int kLeafCountShift = 27;  ///< Leaf: 4 bits of count, 27 bits of offset.
inline constexpr uint32_t kMaxLeafCount = 15;
inline constexpr uint32_t kMaxLeafOffset = (1u << kLeafCountShift) - 1;

inline NodeRef make_leaf_ref(uint32_t offset, uint32_t count) {
    return kLeafFlag | (count << kLeafCountShift) | offset;
}
inline bool is_leaf(NodeRef r) { return (r & kLeafFlag) != 0 && r != kEmptyRef; }
inline uint32_t leaf_offset(NodeRef r) { return r & kMaxLeafOffset; }
inline uint32_t leaf_count(NodeRef r) { return (r >> kLeafCountShift) & 0xF; }

/// Eight child boxes, SoA; empty slots have an inverted box that no ray hits. 224 bytes.
struct alignas(64) WideNode {
    float lo_x[kBvhWidth], hi_x[kBvhWidth];
    float lo_y[kBvhWidth], hi_y[kBvhWidth];
    float lo_z[kBvhWidth], hi_z[kBvhWidth];
    NodeRef child[kBvhWidth];
};

/// A node of eight empty slots.
inline WideNode empty_wide_node() {
    WideNode node;
    for (int i = 0; i < kBvhWidth; ++i) {
        node.lo_x[i] = node.lo_y[i] = node.lo_z[i] = kInfinity;
        node.hi_x[i] = node.hi_y[i] = node.hi_z[i] = -kInfinity;
        node.child[i] = kEmptyRef;
    }
    return node;
}

/// Slot i of node: the child `ref` in `box`.
inline void set_slot(WideNode& node, int i, const Bounds3f& box, NodeRef ref) {
    node.lo_x[i] = box.min.x;
    node.lo_y[i] = box.min.y;
    node.lo_z[i] = box.min.z;
    node.hi_x[i] = box.max.x;
    node.hi_y[i] = box.max.y;
    node.hi_z[i] = box.max.z;
    node.child[i] = ref;
}

struct WideBvh {
    std::vector<WideNode, HugePageAllocator<WideNode>> nodes;
    NodeRef root = kEmptyRef;  ///< An inner node index, a leaf (tiny inputs), or empty.
    Bounds3f bounds;

    size_t bytes() const { return nodes.size() * sizeof(WideNode); }
};

}  // namespace lucent
