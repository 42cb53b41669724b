// SPDX-License-Identifier: MIT
// Binned SAH build: 32 bins on each of the three axes, object-median splits below a depth limit,
// the two halves of large nodes built on separate threads and the binning of very large nodes
// split across threads too. Child boxes come out of the bins, so no pass recomputes them.
#include "lucent/accel/bvh_build.h"

#include <algorithm>
#include <atomic>
#include <memory>
#include <thread>

#if defined(__SSE2__)
#include <immintrin.h>
#endif

namespace lucent {
namespace {

constexpr int kBins = 32;
// Nodes with more primitives than this are binned by all threads together.
constexpr uint32_t kParallelBinThreshold = 131072;

// Lane-wise min and max of 4-float arrays (16-byte aligned).
inline void min4(float* a, const float* b) {
#if defined(__SSE2__)
    _mm_store_ps(a, _mm_min_ps(_mm_load_ps(a), _mm_load_ps(b)));
#else
    for (int k = 0; k < 4; ++k) a[k] = std::min(a[k], b[k]);
#endif
}
inline void max4(float* a, const float* b) {
#if defined(__SSE2__)
    _mm_store_ps(a, _mm_max_ps(_mm_load_ps(a), _mm_load_ps(b)));
#else
    for (int k = 0; k < 4; ++k) a[k] = std::max(a[k], b[k]);
#endif
}

/// A box with its centroid box, as 4-lane arrays (lane 3 unused). Centroids are kept doubled
/// (lo + hi), which saves a multiply and changes nothing in the binning.
struct alignas(16) Box4 {
    float lo[4] = {kInfinity, kInfinity, kInfinity, kInfinity};
    float hi[4] = {-kInfinity, -kInfinity, -kInfinity, -kInfinity};
    float clo[4] = {kInfinity, kInfinity, kInfinity, kInfinity};
    float chi[4] = {-kInfinity, -kInfinity, -kInfinity, -kInfinity};

    void add(const BuildPrim& p) {
        alignas(16) float c[4];
        for (int k = 0; k < 4; ++k) c[k] = p.lo[k] + p.hi[k];
        min4(lo, p.lo);
        max4(hi, p.hi);
        min4(clo, c);
        max4(chi, c);
    }
    float half_area() const {
        float dx = hi[0] - lo[0], dy = hi[1] - lo[1], dz = hi[2] - lo[2];
        return dx * dy + dy * dz + dz * dx;
    }
    Bounds3f bounds() const { return Bounds3f{{lo[0], lo[1], lo[2]}, {hi[0], hi[1], hi[2]}}; }
    int longest_centroid_axis() const {
        float dx = chi[0] - clo[0], dy = chi[1] - clo[1], dz = chi[2] - clo[2];
        return (dx > dy && dx > dz) ? 0 : (dy > dz ? 1 : 2);
    }
};

/// A bin: the box of the primitives whose centroids fall in it (no centroid box: the
/// partition computes the children's centroid boxes as it moves the primitives).
struct alignas(16) Bin {
    float lo[4], hi[4];
    uint32_t count;

    void clear() {
        for (int k = 0; k < 4; ++k) {
            lo[k] = kInfinity;
            hi[k] = -kInfinity;
        }
        count = 0;
    }
    void add(const BuildPrim& p) {
        min4(lo, p.lo);
        max4(hi, p.hi);
        ++count;
    }
    void add(const Bin& b) {
        min4(lo, b.lo);
        max4(hi, b.hi);
        count += b.count;
    }
    float half_area() const {
        float dx = hi[0] - lo[0], dy = hi[1] - lo[1], dz = hi[2] - lo[2];
        return dx * dy + dy * dz + dz * dx;
    }
};

struct Bins {
    Bin bin[3][kBins];  // not initialised beyond `n`
    int n = kBins;
    float lo[3] = {0, 0, 0}, scale[3] = {0, 0, 0};

    Bins(const Box4& node, uint32_t count) {
        // Few primitives need few bins: as many bins as primitives, from 4 to 32.
        n = static_cast<int>(std::min<uint32_t>(kBins, std::max<uint32_t>(4, count)));
        for (int a = 0; a < 3; ++a) {
            lo[a] = node.clo[a];
            float extent = node.chi[a] - node.clo[a];
            scale[a] = extent > 0 ? n / extent : 0;
            for (int b = 0; b < n; ++b) bin[a][b].clear();
        }
    }
    int index(const BuildPrim& p, int a) const {
        float c = p.lo[a] + p.hi[a];
        return std::min(n - 1, std::max(0, static_cast<int>((c - lo[a]) * scale[a])));
    }
    void add(const BuildPrim* prims, uint32_t begin, uint32_t end) {
        for (uint32_t i = begin; i < end; ++i) {
            const BuildPrim& p = prims[i];
            bin[0][index(p, 0)].add(p);
            bin[1][index(p, 1)].add(p);
            bin[2][index(p, 2)].add(p);
        }
    }
    void merge(const Bins& o) {
        for (int a = 0; a < 3; ++a)
            for (int b = 0; b < n; ++b) bin[a][b].add(o.bin[a][b]);
    }
};

// The node as built: trivially constructible, so the 2n-node buffer is never touched in full.
struct RawNode {
    float lo[3], hi[3];
    uint32_t first, right, count;
};

// Huge pages, and resize() leaves the elements uninitialised (default-initialisation).
template <typename T>
struct RawAllocator : HugePageAllocator<T> {
    template <typename U>
    struct rebind {
        using other = RawAllocator<U>;
    };
    RawAllocator() = default;
    template <typename U>
    RawAllocator(const RawAllocator<U>&) {}
    template <typename U>
    void construct(U* p) {
        ::new (static_cast<void*>(p)) U;
    }
    template <typename U, typename... Args>
    void construct(U* p, Args&&... args) {
        ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
    }
};

class Builder {
public:
    Builder(BuildPrims& prims, const BuildSettings& s) : m_prims(prims), m_settings(s) {}

    std::vector<BinaryNode> build() {
        // At most 2n - 1 nodes; the array is not initialised, only the nodes made are touched.
        size_t capacity = std::max<size_t>(1, 2 * m_prims.size());
        m_nodes.resize(capacity);
        m_next = 1;
        m_spare_threads = std::max(0, m_settings.threads - 1);
        Box4 box = box_of(0, static_cast<uint32_t>(m_prims.size()));
        build_node(0, 0, static_cast<uint32_t>(m_prims.size()), box, 0);
        std::vector<BinaryNode> nodes(m_next.load());
        for (size_t i = 0; i < nodes.size(); ++i) {
            const RawNode& r = m_nodes[i];
            nodes[i].bounds = Bounds3f{{r.lo[0], r.lo[1], r.lo[2]}, {r.hi[0], r.hi[1], r.hi[2]}};
            nodes[i].first = r.first;
            nodes[i].right = r.right;
            nodes[i].count = r.count;
        }
        return nodes;
    }

private:
    float block_count(uint32_t n) const {
        int b = m_settings.leaf_block;
        return static_cast<float>((n + b - 1) / b);
    }

    Box4 box_of(uint32_t begin, uint32_t end) const {
        Box4 box;
        for (uint32_t i = begin; i < end; ++i) box.add(m_prims[i]);
        return box;
    }

    struct Split {
        uint32_t mid;
        Box4 left, right;
    };

    void build_node(uint32_t index, uint32_t begin, uint32_t end, const Box4& box, int depth) {
        RawNode& node = m_nodes[index];
        for (int k = 0; k < 3; ++k) {
            node.lo[k] = box.lo[k];
            node.hi[k] = box.hi[k];
        }
        node.first = begin;
        node.right = 0;
        node.count = end - begin;
        uint32_t count = end - begin;
        auto max_leaf = static_cast<uint32_t>(m_settings.max_leaf_size);
        if (count <= 1) return;

        Split s;
        if (!sah_split(begin, end, box, depth, count <= max_leaf, &s)) {
            if (count <= max_leaf) return;  // a leaf
            // No useful SAH split (coincident centroids, a deep tree, or the SAH prefers a leaf
            // that is too big): split at the object median.
            s.mid = median_split(begin, end, box);
            s.left = box_of(begin, s.mid);
            s.right = box_of(s.mid, end);
        }
        uint32_t left = m_next.fetch_add(2);
        node.first = left;
        node.right = left + 1;
        node.count = 0;
        if (count > kParallelThreshold && take_thread()) {
            std::thread worker([&, left, depth] { build_node(left, begin, s.mid, s.left, depth + 1); });
            build_node(left + 1, s.mid, end, s.right, depth + 1);
            worker.join();
            ++m_spare_threads;
        } else {
            build_node(left, begin, s.mid, s.left, depth + 1);
            build_node(left + 1, s.mid, end, s.right, depth + 1);
        }
    }

    bool take_thread() {
        int n = m_spare_threads.load();
        while (n > 0)
            if (m_spare_threads.compare_exchange_weak(n, n - 1)) return true;
        return false;
    }

    uint32_t median_split(uint32_t begin, uint32_t end, const Box4& box) {
        int axis = box.longest_centroid_axis();
        uint32_t mid = begin + (end - begin) / 2;
        std::nth_element(m_prims.begin() + begin, m_prims.begin() + mid, m_prims.begin() + end,
                         [axis](const BuildPrim& a, const BuildPrim& b) {
                             return a.lo[axis] + a.hi[axis] < b.lo[axis] + b.hi[axis];
                         });
        return mid;
    }

    // Fills the bins, on several threads for very large nodes.
    void fill(Bins& bins, uint32_t begin, uint32_t end) {
        uint32_t count = end - begin;
        int helpers = 0;
        if (count > kParallelBinThreshold) {
            while (helpers < 7 && take_thread()) ++helpers;
        }
        if (helpers == 0) {
            bins.add(m_prims.data(), begin, end);
            return;
        }
        std::vector<std::unique_ptr<Bins>> partial;
        std::vector<std::thread> workers;
        uint32_t chunk = count / (helpers + 1);
        for (int h = 0; h < helpers; ++h) {
            partial.push_back(std::make_unique<Bins>(bins));  // same ranges, empty bins
            uint32_t b = begin + h * chunk, e = b + chunk;
            workers.emplace_back([&, h, b, e] { partial[h]->add(m_prims.data(), b, e); });
        }
        bins.add(m_prims.data(), begin + helpers * chunk, end);
        for (auto& w : workers) w.join();
        for (auto& p : partial) bins.merge(*p);
        m_spare_threads += helpers;
    }

    // The best SAH split; false when there is none or a leaf is cheaper.
    bool sah_split(uint32_t begin, uint32_t end, const Box4& box, int depth, bool may_be_leaf,
                   Split* out) {
        if (depth >= kMaxSahDepth) return false;
        Bins bins(box, end - begin);
        fill(bins, begin, end);
        const int nb = bins.n;
        float best_cost = kInfinity;
        int best_axis = -1, best_split = 0;
        for (int a = 0; a < 3; ++a) {
            if (bins.scale[a] == 0) continue;
            float right_cost[kBins];
            Bin acc;
            acc.clear();
            for (int b = nb - 1; b > 0; --b) {
                acc.add(bins.bin[a][b]);
                right_cost[b] = acc.count ? acc.half_area() * block_count(acc.count) : kInfinity;
            }
            acc.clear();
            for (int b = 1; b < nb; ++b) {
                acc.add(bins.bin[a][b - 1]);
                if (acc.count == 0) continue;
                float cost = acc.half_area() * block_count(acc.count) + right_cost[b];
                if (cost < best_cost) {
                    best_cost = cost;
                    best_axis = a;
                    best_split = b;
                }
            }
        }
        if (best_axis < 0) return false;
        float area = box.half_area();
        float leaf_cost = area * block_count(end - begin);
        float split_cost = m_settings.traversal_cost * area + best_cost;
        if (may_be_leaf && leaf_cost <= split_cost) return false;
        // Partition, building both children's boxes on the way: each primitive is looked at once.
        Box4 left, right;
        BuildPrim* p = m_prims.data();
        uint32_t i = begin, j = end;
        while (true) {
            while (i < j && bins.index(p[i], best_axis) < best_split) left.add(p[i++]);
            while (i < j && bins.index(p[j - 1], best_axis) >= best_split) right.add(p[--j]);
            if (i >= j) break;
            std::swap(p[i], p[j - 1]);
        }
        if (i == begin || i == end) return false;
        out->mid = i;
        out->left = left;
        out->right = right;
        return true;
    }

    BuildPrims& m_prims;
    const BuildSettings& m_settings;
    std::vector<RawNode, RawAllocator<RawNode>> m_nodes;
    std::atomic<uint32_t> m_next{1};
    std::atomic<int> m_spare_threads{0};
};

}  // namespace

std::vector<BinaryNode> build_binary_bvh(BuildPrims& prims,
                                         const BuildSettings& settings) {
    if (prims.empty()) return {};
    return Builder(prims, settings).build();
}

}  // namespace lucent
