// SPDX-License-Identifier: MIT
// The collapse of a binary tree into 8-wide nodes: a hand-worked case, and on small random trees
// the least SAH cost that a search of every collapse finds, with every primitive in one leaf.
#include "lucent/accel/bvh_build.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

namespace lucent {
namespace {

constexpr float kNodeCost = 1.0f;

BuildSettings settings_of(int max_leaf, int block) {
    BuildSettings s;
    s.max_leaf_size = max_leaf;
    s.leaf_block = block;
    s.traversal_cost = kNodeCost;
    return s;
}

// A leaf reference that keeps the binary leaf's primitive range (count at most 15).
NodeRef range_leaf(uint32_t first, uint32_t count) { return make_leaf_ref(first, count); }

float blocks(uint32_t count, int block) { return float((count + uint32_t(block) - 1) / uint32_t(block)); }

// The wide tree's SAH cost, from its own boxes: a node costs kNodeCost times its box's area,
// a leaf its box's area times its blocks. Also marks each primitive its leaves hold.
float wide_cost(const WideBvh& w, int block, std::vector<int>* held) {
    auto leaf = [&](NodeRef r, float area) {
        for (uint32_t i = 0; i < leaf_count(r); ++i) ++(*held)[leaf_offset(r) + i];
        return area * blocks(leaf_count(r), block);
    };
    if (is_leaf(w.root)) return leaf(w.root, w.bounds.area());
    float total = 0;
    std::vector<std::pair<NodeRef, float>> stack{{w.root, w.bounds.area()}};
    while (!stack.empty()) {
        auto [ref, area] = stack.back();
        stack.pop_back();
        total += kNodeCost * area;
        const WideNode& n = w.nodes[ref];
        for (int i = 0; i < kBvhWidth; ++i) {
            if (n.child[i] == kEmptyRef) continue;
            Bounds3f b(Point3f(n.lo_x[i], n.lo_y[i], n.lo_z[i]),
                       Point3f(n.hi_x[i], n.hi_y[i], n.hi_z[i]));
            if (is_leaf(n.child[i]))
                total += leaf(n.child[i], b.area());
            else
                stack.push_back({n.child[i], b.area()});
        }
    }
    return total;
}

// The least cost over every collapse, by exhaustive search (small trees only): each wide node
// takes any frontier of at most eight nodes below it, and each frontier node is a leaf (if its
// primitives fit one) or a wide node in turn.
struct Search {
    const std::vector<BinaryNode>& b;
    int max_leaf, block;
    std::vector<uint32_t> first, count;

    Search(const std::vector<BinaryNode>& tree, int max_leaf_, int block_)
        : b(tree), max_leaf(max_leaf_), block(block_), first(tree.size()), count(tree.size()) {
        for (size_t i = tree.size(); i-- > 0;) {
            if (tree[i].count > 0) {
                first[i] = tree[i].first;
                count[i] = tree[i].count;
            } else {
                first[i] = first[tree[i].first];
                count[i] = count[tree[i].first] + count[tree[i].right];
            }
        }
    }
    // All frontiers of at most `most` nodes covering node i's subtree.
    std::vector<std::vector<uint32_t>> frontiers(uint32_t i, size_t most) const {
        std::vector<std::vector<uint32_t>> out{{i}};
        if (b[i].count > 0 || most < 2) return out;
        for (const auto& l : frontiers(b[i].first, most - 1))
            for (const auto& r : frontiers(b[i].right, most - l.size())) {
                std::vector<uint32_t> f = l;
                f.insert(f.end(), r.begin(), r.end());
                out.push_back(f);
            }
        return out;
    }
    float as_node(uint32_t i) const {  // node i as a wide node
        float best = kInfinity;
        for (const auto& l : frontiers(b[i].first, kBvhWidth - 1))
            for (const auto& r : frontiers(b[i].right, kBvhWidth - l.size())) {
                float c = kNodeCost * b[i].bounds.area();
                for (uint32_t f : l) c += best_of(f);
                for (uint32_t f : r) c += best_of(f);
                best = std::min(best, c);
            }
        return best;
    }
    float best_of(uint32_t i) const {
        float leaf = count[i] <= uint32_t(max_leaf) ? b[i].bounds.area() * blocks(count[i], block)
                                                    : kInfinity;
        return b[i].count > 0 ? leaf : std::min(leaf, as_node(i));
    }
};

BinaryNode leaf_node(const Bounds3f& box, uint32_t first, uint32_t count) {
    BinaryNode n;
    n.bounds = box;
    n.first = first;
    n.count = count;
    return n;
}

BinaryNode inner_node(const Bounds3f& box, uint32_t left) {
    BinaryNode n;
    n.bounds = box;
    n.first = left;
    n.right = left + 1;
    return n;
}

Bounds3f cube(float x, float size) { return Bounds3f(Point3f(x, 0, 0), Point3f(x + size, size, size)); }

TEST(CollapseToWide, OpensBothChildrenOfABalancedTreeIntoOneNode) {
    // root -> A, B; A -> leaves 0, 1; B -> leaves 2, 3; one primitive each, leaves of one.
    std::vector<BinaryNode> t = {inner_node(cube(0, 4), 1),     inner_node(cube(0, 2), 3),
                                 inner_node(cube(2, 2), 5),     leaf_node(cube(0, 1), 0, 1),
                                 leaf_node(cube(1, 1), 1, 1),   leaf_node(cube(2, 1), 2, 1),
                                 leaf_node(cube(3, 1), 3, 1)};
    WideBvh w = collapse_to_wide(t, settings_of(1, 1), range_leaf);
    ASSERT_EQ(w.nodes.size(), 1u);
    int leaves = 0;
    for (int i = 0; i < kBvhWidth; ++i) leaves += is_leaf(w.nodes[0].child[i]);
    EXPECT_EQ(leaves, 4);
}

TEST(CollapseToWide, MergesTwoLeavesThatOneBlockHolds) {
    // Two primitives filling their parent's box: one leaf of one block (cost area(A)) is cheaper
    // than a node over two leaves (kNodeCost area(A) + two leaves of nearly its area).
    std::vector<BinaryNode> t = {inner_node(cube(0, 4), 1), inner_node(cube(0, 2), 3),
                                 leaf_node(cube(2, 2), 2, 1), leaf_node(cube(0, 2), 0, 1),
                                 leaf_node(Bounds3f(Point3f(0.1f, 0, 0), Point3f(2, 2, 2)), 1, 1)};
    WideBvh w = collapse_to_wide(t, settings_of(4, 4), range_leaf);
    // The root too holds three primitives in one block: all of it is one leaf.
    ASSERT_TRUE(is_leaf(w.root));
    EXPECT_EQ(leaf_count(w.root), 3u);
    // With leaves of one primitive at most, nothing may merge: one node, three leaves.
    WideBvh split = collapse_to_wide(t, settings_of(1, 1), range_leaf);
    ASSERT_EQ(split.nodes.size(), 1u);
}

TEST(CollapseToWide, FindsTheLeastCostOfEveryCollapseOnRandomTrees) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(0, 1);
    for (int trial = 0; trial < 60; ++trial) {
        const int n = 6 + trial % 9;  // 6 to 14 primitives
        const int max_leaf = 1 + trial % 3, block = trial % 2 ? 1 : 2;
        BuildPrims prims;
        for (int i = 0; i < n; ++i) {
            Point3f p(u(rng) * 10, u(rng) * 10, u(rng) * 10);
            prims.push_back(BuildPrim(Bounds3f(p, p + Vector3f(u(rng), u(rng), u(rng))), i));
        }
        BuildSettings s = settings_of(max_leaf, block);
        std::vector<BinaryNode> binary = build_binary_bvh(prims, s);
        WideBvh w = collapse_to_wide(binary, s, range_leaf);
        std::vector<int> held(size_t(n), 0);
        const float cost = wide_cost(w, block, &held);
        EXPECT_EQ(held, std::vector<int>(size_t(n), 1)) << trial;
        const Search search(binary, max_leaf, block);
        const float least = search.best_of(0);
        EXPECT_NEAR(cost, least, 1e-4f * least) << trial << ": " << n << " primitives";
    }
}

}  // namespace
}  // namespace lucent
