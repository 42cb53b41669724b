// SPDX-License-Identifier: MIT
// Traversal of an 8-wide BVH, templated on the leaf test (Tungsten's BinaryBvh::trace idea):
// closest hit visits children front to back; any hit stops at the first leaf that reports one.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <utility>

#if defined(__AVX2__)
#include <immintrin.h>
#endif

#include "lucent/accel/bvh_node.h"
#include "lucent/core/ray.h"

namespace lucent {

/// Bytes of one row of a WideNode's planes (lo_x, hi_x, lo_y, ...): lo and hi of an axis are
/// neighbours, an even and an odd row.
inline constexpr uint32_t kNodeRow = sizeof(float) * kBvhWidth;

/// Per-ray constants of the slab test.
struct BoxRay {
    float ox, oy, oz;
    float ix, iy, iz;  ///< 1 / direction, with zero components replaced by a tiny value.
    float t_min;
    // Byte offsets within WideNode of the near planes on each axis, chosen once per ray by the
    // sign of the direction (Embree's nearX/nearY/nearZ), so no per-node selection. Each far
    // plane is the near one's partner row: offset ^ kNodeRow (far_row).
    uint32_t near_x, near_y, near_z;

    // Always inlined: it runs once per ray per tree, and out of line it cost 5% of a render.
#if defined(__GNUC__)
    __attribute__((always_inline))
#endif
    explicit BoxRay(const Ray& ray) : ox(ray.o.x), oy(ray.o.y), oz(ray.o.z), t_min(ray.t_min) {
        // 1/0 would give 0 * inf = NaN for origins on a slab; a tiny value keeps it finite.
        auto safe_inverse = [](float d) {
            return std::fabs(d) < 1e-18f ? std::copysign(1e18f, d) : 1.0f / d;
        };
        ix = safe_inverse(ray.d.x);
        iy = safe_inverse(ray.d.y);
        iz = safe_inverse(ray.d.z);
        // By the direction's sign bit, which the inverse keeps (copysign for a zero): the node
        // loads then need not wait for the divisions (a camera ray that misses spent half its
        // tree's time in that wait).
        near_x = std::signbit(ray.d.x) ? 1 * kNodeRow : 0 * kNodeRow;
        near_y = std::signbit(ray.d.y) ? 3 * kNodeRow : 2 * kNodeRow;
        near_z = std::signbit(ray.d.z) ? 5 * kNodeRow : 4 * kNodeRow;
    }
};

// Box test slack: float rounding of the slab distances is a few ulps; widening the far distance
// keeps boxes that the ray grazes (a box must never be culled that a primitive inside is hit in).
inline constexpr float kBoxSlack = 1.0f + 4.0f * kFloatEpsilon;

inline const float* node_row(const WideNode& node, uint32_t offset) {
    return reinterpret_cast<const float*>(reinterpret_cast<const char*>(&node) + offset);
}

/// Distances to the eight child boxes (entry distance, or +inf for a miss) and a hit bit mask.
/// kFarFromNear: see below; the same boxes and distances either way.
template <bool kFarFromNear = false>
inline uint32_t intersect_children(const WideNode& node, const BoxRay& r, float t_far,
                                   float* t_near) {
    static_assert(offsetof(WideNode, hi_x) == kNodeRow, "SoA rows");
    const float* nx = node_row(node, r.near_x);
    const float* ny = node_row(node, r.near_y);
    const float* nz = node_row(node, r.near_z);
    // A far row is its near row's partner, one row off: with kFarFromNear, the near row's
    // address with kNodeRow's bit flipped (the node is 64-byte aligned), so that the closest-hit
    // loop needs three offsets instead of six (camera rays on the bunny 1.01x to 1.04x as fast);
    // else the node plus the partner offset, which the any-hit loop, with fewer values live,
    // keeps in registers (0.94x with the flip).
    auto far_row = [&](const float* near, uint32_t near_offset) {
        if constexpr (kFarFromNear)
            return reinterpret_cast<const float*>(reinterpret_cast<uintptr_t>(near) ^ kNodeRow);
        else
            return node_row(node, near_offset ^ kNodeRow);
    };
    const float* fx = far_row(nx, r.near_x);
    const float* fy = far_row(ny, r.near_y);
    const float* fz = far_row(nz, r.near_z);
#if defined(__AVX2__)
    __m256 ox = _mm256_set1_ps(r.ox), oy = _mm256_set1_ps(r.oy), oz = _mm256_set1_ps(r.oz);
    __m256 ix = _mm256_set1_ps(r.ix), iy = _mm256_set1_ps(r.iy), iz = _mm256_set1_ps(r.iz);
    __m256 tnx = _mm256_mul_ps(_mm256_sub_ps(_mm256_load_ps(nx), ox), ix);
    __m256 tny = _mm256_mul_ps(_mm256_sub_ps(_mm256_load_ps(ny), oy), iy);
    __m256 tnz = _mm256_mul_ps(_mm256_sub_ps(_mm256_load_ps(nz), oz), iz);
    __m256 tfx = _mm256_mul_ps(_mm256_sub_ps(_mm256_load_ps(fx), ox), ix);
    __m256 tfy = _mm256_mul_ps(_mm256_sub_ps(_mm256_load_ps(fy), oy), iy);
    __m256 tfz = _mm256_mul_ps(_mm256_sub_ps(_mm256_load_ps(fz), oz), iz);
    __m256 tn = _mm256_max_ps(_mm256_max_ps(tnx, tny), _mm256_max_ps(tnz, _mm256_set1_ps(r.t_min)));
    __m256 tf = _mm256_min_ps(_mm256_min_ps(tfx, tfy), _mm256_min_ps(tfz, _mm256_set1_ps(t_far)));
    __m256 hit = _mm256_cmp_ps(tn, _mm256_mul_ps(tf, _mm256_set1_ps(kBoxSlack)), _CMP_LE_OQ);
    _mm256_store_ps(t_near, tn);
    return static_cast<uint32_t>(_mm256_movemask_ps(hit));
#else
    uint32_t mask = 0;
    for (int i = 0; i < kBvhWidth; ++i) {
        float tn = std::max(std::max((nx[i] - r.ox) * r.ix, (ny[i] - r.oy) * r.iy),
                            std::max((nz[i] - r.oz) * r.iz, r.t_min));
        float tf = std::min(std::min((fx[i] - r.ox) * r.ix, (fy[i] - r.oy) * r.iy),
                            std::min((fz[i] - r.oz) * r.iz, t_far));
        t_near[i] = tn;
        mask |= uint32_t(tn <= tf * kBoxSlack) << i;
    }
    return mask;
#endif
}

inline int count_trailing_zeros(uint32_t x) { return __builtin_ctz(x); }

/// Depth of the traversal stack: 7 entries a level for 8-wide nodes, and build depth is bounded.
inline constexpr int kTraversalStackSize = 640;

/// A leaf test that also counts the nodes a traversal visits, interior and leaf, for the
/// bvh_nodes debug image. Plain leaf tests have no count_node(), and for them the traversal
/// compiles exactly as it would without counting.
template <typename LeafFn>
struct CountingLeaf {
    LeafFn leaf;
    uint32_t* nodes;
    void count_node() const { ++*nodes; }
    template <typename... Args>
    decltype(auto) operator()(Args&&... args) {
        return leaf(std::forward<Args>(args)...);
    }
};

/// Tells a counting leaf test that a node was visited; nothing for any other.
template <typename LeafFn>
inline void count_node(const LeafFn& leaf) {
    if constexpr (requires { leaf.count_node(); }) leaf.count_node();
}

/// Closest-hit traversal. leaf(offset, count, t_far) tests a leaf's primitives and lowers t_far
/// when it finds a closer hit. Children are visited nearest first and skipped once a hit is
/// closer than their box. A CountingLeaf hears of every node visited.
template <typename LeafFn>
inline void traverse_closest(const WideBvh& bvh, const Ray& ray, float& t_far, LeafFn&& leaf) {
    if (bvh.root == kEmptyRef) return;
    if (is_leaf(bvh.root)) {
        count_node(leaf);
        leaf(leaf_offset(bvh.root), leaf_count(bvh.root), t_far);
        return;
    }
    BoxRay box_ray(ray);
    struct Entry {
        NodeRef ref;
        float t;
    };
    Entry stack[kTraversalStackSize];
    int top = 0;
    stack[top++] = {bvh.root, ray.t_min};
    while (top > 0) {
        Entry e = stack[--top];
        // With the slack of the box test that pushed it: a box entered where a primitive is
        // hit, an ulp past its computed entry, must not be dropped once a hit at that t (a tie
        // for the lower index) or an ulp further is found.
        if (e.t > t_far * kBoxSlack) continue;
        NodeRef ref = e.ref;
        while (!is_leaf(ref)) {
            count_node(leaf);
            const WideNode& node = bvh.nodes[ref];
            alignas(32) float t_near[kBvhWidth];
            uint32_t mask = intersect_children<true>(node, box_ray, t_far, t_near);
            if (mask == 0) goto pop;
            int first = count_trailing_zeros(mask);
            mask &= mask - 1;
            if (mask == 0) {
                ref = node.child[first];  // one child hit: descend without touching the stack
                continue;
            }
            // Several hits: push them sorted so that the nearest is popped first.
            int base = top;
            stack[top++] = {node.child[first], t_near[first]};
            while (mask) {
                int i = count_trailing_zeros(mask);
                mask &= mask - 1;
                Entry c{node.child[i], t_near[i]};
                int j = top++;
                while (j > base && stack[j - 1].t < c.t) {
                    stack[j] = stack[j - 1];
                    --j;
                }
                stack[j] = c;
            }
            ref = stack[--top].ref;
        }
        count_node(leaf);
        leaf(leaf_offset(ref), leaf_count(ref), t_far);
    pop:;
    }
}

/// Any-hit traversal: returns true as soon as leaf(offset, count, t_far) does. Children are
/// not sorted: measured on the bunny's shadow rays, sorting costs more than it saves.
template <typename LeafFn>
inline bool traverse_any(const WideBvh& bvh, const Ray& ray, float t_far, LeafFn&& leaf) {
    if (bvh.root == kEmptyRef) return false;
    if (is_leaf(bvh.root)) return leaf(leaf_offset(bvh.root), leaf_count(bvh.root), t_far);
    BoxRay box_ray(ray);
    NodeRef stack[kTraversalStackSize];
    int top = 0;
    stack[top++] = bvh.root;
    while (top > 0) {
        NodeRef ref = stack[--top];
        if (is_leaf(ref)) {
            if (leaf(leaf_offset(ref), leaf_count(ref), t_far)) return true;
            continue;
        }
        const WideNode& node = bvh.nodes[ref];
        alignas(32) float t_near[kBvhWidth];
        uint32_t mask = intersect_children(node, box_ray, t_far, t_near);
        while (mask) {
            int i = count_trailing_zeros(mask);
            mask &= mask - 1;
            stack[top++] = node.child[i];
        }
    }
    return false;
}

}  // namespace lucent
