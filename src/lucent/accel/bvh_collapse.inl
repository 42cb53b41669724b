// SPDX-License-Identifier: MIT
// Collapse of a binary BVH into 8-wide nodes by least SAH cost (included from bvh_build.h).
#pragma once

#include <algorithm>
#include <array>

namespace lucent {

template <typename MakeLeaf>
WideBvh collapse_to_wide(const std::vector<BinaryNode>& binary, const BuildSettings& settings,
                         MakeLeaf&& make_leaf) {
    WideBvh wide;
    if (binary.empty()) return wide;
    wide.bounds = binary[0].bounds;
    const size_t n = binary.size();
    // Each node's primitive range: a subtree's leaves are consecutive ranges, left then right.
    std::vector<uint32_t> first(n), count(n);
    // cost[i][k]: the least cost of node i's subtree as at most k + 1 subtrees side by side;
    // split[i][k]: how many of those go left (0: fewer than k + 1 are better, or i is a leaf).
    std::vector<std::array<float, kBvhWidth>> cost(n);
    std::vector<std::array<uint8_t, kBvhWidth>> split(n);
    std::vector<uint8_t> leaf(n, 0);  // the subtree as one leaf
    const uint32_t max_leaf = uint32_t(settings.max_leaf_size);
    const uint32_t block = uint32_t(std::max(1, settings.leaf_block));
    auto leaf_cost = [&](size_t i) {
        return binary[i].bounds.area() * float((count[i] + block - 1) / block);
    };
    // Children have higher indices than their parent: a reverse sweep sees them first.
    for (size_t i = n; i-- > 0;) {
        const BinaryNode& b = binary[i];
        split[i].fill(0);
        if (b.count > 0) {
            first[i] = b.first;
            count[i] = b.count;
            leaf[i] = 1;
            cost[i].fill(leaf_cost(i));
            continue;
        }
        const uint32_t l = b.first, r = b.right;
        first[i] = first[l];
        count[i] = count[l] + count[r];
        // The subtree's slots shared between its two children, for 2 to 8 slots.
        float shared[kBvhWidth + 1];
        uint8_t best_left[kBvhWidth + 1] = {};
        for (int slots = 2; slots <= kBvhWidth; ++slots) {
            shared[slots] = kInfinity;
            for (int k = 1; k < slots; ++k) {
                float c = cost[l][size_t(k - 1)] + cost[r][size_t(slots - k - 1)];
                if (c < shared[slots]) {
                    shared[slots] = c;
                    best_left[slots] = uint8_t(k);
                }
            }
        }
        const float as_node = settings.traversal_cost * b.bounds.area() + shared[kBvhWidth];
        const bool can_be_leaf = count[i] <= max_leaf && first[l] + count[l] == first[r];
        const float as_leaf = can_be_leaf ? leaf_cost(i) : kInfinity;
        leaf[i] = as_leaf <= as_node;
        cost[i][0] = std::min(as_leaf, as_node);
        split[i][0] = best_left[kBvhWidth];  // the split of its own wide node's 8 slots
        for (int k = 1; k < kBvhWidth; ++k) {
            if (shared[k + 1] < cost[i][size_t(k - 1)]) {
                cost[i][size_t(k)] = shared[k + 1];
                split[i][size_t(k)] = best_left[k + 1];
            } else {
                cost[i][size_t(k)] = cost[i][size_t(k - 1)];
                split[i][size_t(k)] = 0;
            }
        }
    }
    if (leaf[0]) {
        wide.root = make_leaf(first[0], count[0]);
        return wide;
    }
    // The subtrees that node i's subtree becomes in at most `slots` slots, as the costs chose.
    uint32_t children[kBvhWidth];
    int n_children = 0;
    auto expand = [&](auto&& self, uint32_t i, int slots) -> void {
        while (slots > 1 && !leaf[i] && split[i][size_t(slots - 1)] == 0) --slots;
        if (slots == 1 || leaf[i]) {
            children[n_children++] = i;
            return;
        }
        int k = split[i][size_t(slots - 1)];
        self(self, binary[i].first, k);
        self(self, binary[i].right, slots - k);
    };
    struct Pending {
        uint32_t binary_index;
        uint32_t wide_index;
    };
    std::vector<Pending> pending{{0, 0}};
    wide.nodes.reserve(n / 4 + 1);
    wide.nodes.emplace_back();
    wide.root = 0;
    while (!pending.empty()) {
        const Pending p = pending.back();
        pending.pop_back();
        const BinaryNode& b = binary[p.binary_index];
        n_children = 0;
        const int k = split[p.binary_index][0];
        expand(expand, b.first, k);
        expand(expand, b.right, kBvhWidth - k);
        WideNode node = empty_wide_node();
        for (int i = 0; i < n_children; ++i) {
            const uint32_t c = children[i];
            NodeRef ref;
            if (leaf[c]) {
                ref = make_leaf(first[c], count[c]);
            } else {
                ref = static_cast<uint32_t>(wide.nodes.size());
                wide.nodes.emplace_back();
                pending.push_back({c, ref});
            }
            set_slot(node, i, binary[c].bounds, ref);
        }
        wide.nodes[p.wide_index] = node;
    }
    return wide;
}

}  // namespace lucent
