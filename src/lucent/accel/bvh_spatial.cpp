// SPDX-License-Identifier: MIT
// Spatial-split build (SBVH). Each node's references are a vector of their own: spatial splits
// make more references than came in, so the in-place partition of bvh_build.cpp does not apply.
// Object splits are binned on centroids as there; spatial splits are binned on the node's box,
// each reference clipped into every bin it crosses; straddling references are split, or kept
// whole on one side where that costs less (Stich et al.'s reference unsplitting).
#include "lucent/accel/bvh_spatial.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <thread>
#include <utility>

namespace lucent {
namespace {

constexpr int kObjectBins = 32;
constexpr int kSpatialBins = 16;
constexpr int kMaxBins = std::max(kObjectBins, kSpatialBins);

/// A reference: a primitive's id and the box of the part of it that this reference covers.
/// 28 bytes against BuildPrim's 48 (whose SIMD layout this builder does not use): the build's
/// peak is a node's references and its children's.
struct Ref {
    float lo[3], hi[3];
    uint32_t id;
};

// A box as plain arrays, as the references hold them (Bounds3f's Point3f picks a component by
// branches, and the binning loops index by axis).
struct Box {
    float lo[3] = {kInfinity, kInfinity, kInfinity};
    float hi[3] = {-kInfinity, -kInfinity, -kInfinity};

    void add(const float* l, const float* h) {
        for (int k = 0; k < 3; ++k) {
            lo[k] = std::min(lo[k], l[k]);
            hi[k] = std::max(hi[k], h[k]);
        }
    }
    void add(const Box& b) { add(b.lo, b.hi); }
    void add(const Ref& p) { add(p.lo, p.hi); }
    bool empty() const { return lo[0] > hi[0] || lo[1] > hi[1] || lo[2] > hi[2]; }
    float half_area() const {
        if (empty()) return 0;
        float dx = hi[0] - lo[0], dy = hi[1] - lo[1], dz = hi[2] - lo[2];
        return dx * dy + dy * dz + dz * dx;
    }
    Bounds3f bounds() const { return Bounds3f{{lo[0], lo[1], lo[2]}, {hi[0], hi[1], hi[2]}}; }
};

Box box_of(const Ref& p) {
    Box b;
    b.add(p);
    return b;
}
Box box_of(const Bounds3f& b) {
    Box r;
    for (int k = 0; k < 3; ++k) {
        r.lo[k] = b.min[k];
        r.hi[k] = b.max[k];
    }
    return r;
}
Box intersection(const Box& a, const Box& b) {
    Box r;
    for (int k = 0; k < 3; ++k) {
        r.lo[k] = std::max(a.lo[k], b.lo[k]);
        r.hi[k] = std::min(a.hi[k], b.hi[k]);
    }
    return r;
}
Ref with_box(const Box& b, uint32_t id) {
    return Ref{{b.lo[0], b.lo[1], b.lo[2]}, {b.hi[0], b.hi[1], b.hi[2]}, id};
}

using Refs = std::vector<Ref>;

/// A tree under construction: node 0 is its root; a leaf's `first` indexes `refs`.
struct Subtree {
    std::vector<BinaryNode> nodes;
    Refs refs;
};

class SpatialBuilder {
public:
    SpatialBuilder(const BuildSettings& s, const SpatialSettings& sp, const SplitReferenceFn& f)
        : m_settings(s), m_spatial(sp), m_split(f) {}

    /// Builds over prims, which it empties (their memory is the build's).
    Subtree build(BuildPrims& prims) {
        Refs refs;
        refs.reserve(prims.size());
        for (const BuildPrim& p : prims)
            refs.push_back(Ref{{p.lo[0], p.lo[1], p.lo[2]}, {p.hi[0], p.hi[1], p.hi[2]}, p.id});
        prims = BuildPrims();
        Box box;
        for (const Ref& p : refs) box.add(p);
        m_root_area = box.half_area();
        m_spare_threads = std::max(0, m_settings.threads - 1);
        double budget = double(m_spatial.max_growth) * double(refs.size());
        Subtree out;
        out.nodes.reserve(2 * refs.size() / std::max(1, m_settings.max_leaf_size) + 16);
        out.refs.reserve(refs.size() + refs.size() / 8);
        build_node(std::move(refs), box, budget, 0, out);
        return out;
    }

private:
    enum class SplitKind { None, Object, Spatial };
    struct Split {
        SplitKind kind = SplitKind::None;
        float cost = kInfinity;
        int axis = 0;
        int bin = 0;      ///< Object: the first bin on the right.
        float pos = 0;    ///< Spatial: the plane.
        size_t grown = 0; ///< Spatial: references added (as binned).
        Box left, right;  ///< Object: the children's boxes.
        // Object binning, kept for the partition.
        float lo = 0, scale = 0;
        int bins = 0;
    };

    float blocks(size_t n) const {
        size_t b = static_cast<size_t>(m_settings.leaf_block);
        return static_cast<float>((n + b - 1) / b);
    }

    static float centroid(const Ref& p, int a) { return p.lo[a] + p.hi[a]; }

    // The SAH sweep over one axis's bins: the cheapest plane between two bins, from each bin's
    // box and the references that start (enter) and end (leave) in it.
    struct Sweep {
        float cost = kInfinity;
        int bin = 0;  ///< The first bin on the right of the plane.
        Box left, right;
        uint32_t left_count = 0, right_count = 0;
    };
    Sweep sweep(const Box* bin, const uint32_t* enter, const uint32_t* leave, int nb) const {
        Sweep best;
        Box right_box[kMaxBins];
        float right_cost[kMaxBins];
        uint32_t right_count[kMaxBins];
        Box acc;
        uint32_t n = 0;
        for (int b = nb - 1; b > 0; --b) {
            acc.add(bin[b]);
            n += leave[b];
            right_box[b] = acc;
            right_count[b] = n;
            right_cost[b] = n ? acc.half_area() * blocks(n) : kInfinity;
        }
        acc = Box();
        n = 0;
        for (int b = 1; b < nb; ++b) {
            acc.add(bin[b - 1]);
            n += enter[b - 1];
            if (n == 0) continue;
            float cost = acc.half_area() * blocks(n) + right_cost[b];
            if (cost < best.cost) {
                best = Sweep{cost, b, acc, right_box[b], n, right_count[b]};
            }
        }
        return best;
    }

    Split object_split(const Refs& refs) const {
        Split best;
        float clo[3] = {kInfinity, kInfinity, kInfinity};
        float chi[3] = {-kInfinity, -kInfinity, -kInfinity};
        for (const Ref& p : refs)
            for (int a = 0; a < 3; ++a) {
                clo[a] = std::min(clo[a], centroid(p, a));
                chi[a] = std::max(chi[a], centroid(p, a));
            }
        int nb = static_cast<int>(std::min<size_t>(kObjectBins, std::max<size_t>(4, refs.size())));
        for (int a = 0; a < 3; ++a) {
            float extent = chi[a] - clo[a];
            if (!(extent > 0)) continue;
            float scale = nb / extent;
            Box bin[kObjectBins];
            uint32_t count[kObjectBins] = {};
            for (const Ref& p : refs) {
                int b = bin_index(centroid(p, a), clo[a], scale, nb);
                bin[b].add(p);
                ++count[b];
            }
            Sweep s = sweep(bin, count, count, nb);
            if (s.cost < best.cost) {
                best.kind = SplitKind::Object;
                best.cost = s.cost;
                best.axis = a;
                best.bin = s.bin;
                best.left = s.left;
                best.right = s.right;
                best.lo = clo[a];
                best.scale = scale;
                best.bins = nb;
            }
        }
        return best;
    }

    static int bin_index(float x, float lo, float scale, int nb) {
        return std::min(nb - 1, std::max(0, static_cast<int>((x - lo) * scale)));
    }

    // The plane between spatial bins b and b + 1.
    static float plane(const Box& box, int a, int b) {
        return box.lo[a] + (box.hi[a] - box.lo[a]) * (float(b + 1) / float(kSpatialBins));
    }

    Split spatial_split(const Refs& refs, const Box& box) const {
        Split best;
        for (int a = 0; a < 3; ++a) {
            float extent = box.hi[a] - box.lo[a];
            if (!(extent > 0)) continue;
            float scale = kSpatialBins / extent;
            Box bin[kSpatialBins];
            uint32_t enter[kSpatialBins] = {}, leave[kSpatialBins] = {};
            for (const Ref& p : refs) {
                int b0 = bin_index(p.lo[a], box.lo[a], scale, kSpatialBins);
                int b1 = bin_index(p.hi[a], box.lo[a], scale, kSpatialBins);
                Box cur = box_of(p);
                for (int b = b0; b < b1; ++b) {
                    Bounds3f l, r;
                    m_split(p.id, cur.bounds(), a, plane(box, a, b), &l, &r);
                    if (!l.empty()) bin[b].add(box_of(l));
                    cur = box_of(r);
                    if (cur.empty()) break;
                }
                if (!cur.empty()) bin[b1].add(cur);
                ++enter[b0];
                ++leave[b1];
            }
            Sweep s = sweep(bin, enter, leave, kSpatialBins);
            if (s.cost < best.cost) {
                best.kind = SplitKind::Spatial;
                best.grown = s.left_count + s.right_count - refs.size();
                best.cost = s.cost;
                best.axis = a;
                best.pos = plane(box, a, s.bin - 1);
            }
        }
        return best;
    }

    void partition_object(Refs& refs, const Split& s, Refs& left, Refs& right) const {
        for (const Ref& p : refs) {
            int b = bin_index(centroid(p, s.axis), s.lo, s.scale, s.bins);
            (b < s.bin ? left : right).push_back(p);
        }
    }

    void partition_spatial(Refs& refs, const Split& s, Refs& left, Refs& right) const {
        const int a = s.axis;
        Box lbox, rbox;
        Refs straddling;
        for (const Ref& p : refs) {
            if (p.hi[a] <= s.pos) {
                left.push_back(p);
                lbox.add(p);
            } else if (p.lo[a] >= s.pos) {
                right.push_back(p);
                rbox.add(p);
            } else {
                straddling.push_back(p);
            }
        }
        // Straddling references in a fixed order, each split or kept whole on the cheaper side
        // given the boxes so far (raw counts: block counts would make the choice a step).
        for (const Ref& p : straddling) {
            Bounds3f l, r;
            m_split(p.id, box_of(p).bounds(), a, s.pos, &l, &r);
            if (l.empty() || r.empty()) {  // clipping found the primitive on one side only
                (l.empty() ? right : left).push_back(p);
                (l.empty() ? rbox : lbox).add(p);
                continue;
            }
            Box whole = box_of(p), lpart = box_of(l), rpart = box_of(r);
            auto nl = float(left.size()), nr = float(right.size());
            Box lw = lbox, rw = rbox, ls = lbox, rs = rbox;
            lw.add(whole);
            rw.add(whole);
            ls.add(lpart);
            rs.add(rpart);
            float split_cost = ls.half_area() * (nl + 1) + rs.half_area() * (nr + 1);
            float left_cost = lw.half_area() * (nl + 1) + rbox.half_area() * nr;
            float right_cost = lbox.half_area() * nl + rw.half_area() * (nr + 1);
            if (left_cost <= split_cost && left_cost <= right_cost) {
                left.push_back(p);
                lbox = lw;
            } else if (right_cost <= split_cost) {
                right.push_back(p);
                rbox = rw;
            } else {
                left.push_back(with_box(lpart, p.id));
                right.push_back(with_box(rpart, p.id));
                lbox = ls;
                rbox = rs;
            }
        }
    }

    void median_partition(Refs& refs, const Box& box, Refs& left, Refs& right) const {
        int axis = 0;
        float best = -1;
        for (int a = 0; a < 3; ++a)
            if (box.hi[a] - box.lo[a] > best) {
                best = box.hi[a] - box.lo[a];
                axis = a;
            }
        auto mid = refs.begin() + refs.size() / 2;
        std::nth_element(refs.begin(), mid, refs.end(),
                         [axis](const Ref& x, const Ref& y) {
                             return centroid(x, axis) < centroid(y, axis);
                         });
        left.assign(refs.begin(), mid);
        right.assign(mid, refs.end());
    }

    void make_leaf(Refs& refs, uint32_t index, Subtree& out) const {
        BinaryNode& node = out.nodes[index];
        node.first = static_cast<uint32_t>(out.refs.size());
        node.count = static_cast<uint32_t>(refs.size());
        node.right = 0;
        out.refs.insert(out.refs.end(), refs.begin(), refs.end());
    }

    void build_node(Refs refs, const Box& box, double budget, int depth, Subtree& out) {
        auto index = static_cast<uint32_t>(out.nodes.size());
        out.nodes.emplace_back();
        out.nodes[index].bounds = box.bounds();
        const size_t n = refs.size();
        const auto max_leaf = static_cast<size_t>(m_settings.max_leaf_size);
        if (n <= 1) return make_leaf(refs, index, out);

        Split best;
        if (depth < kMaxSahDepth) {
            best = object_split(refs);
            // Spatial splits where the object split's children overlap and the budget allows.
            if (budget >= 1 && best.kind == SplitKind::Object &&
                intersection(best.left, best.right).half_area() >
                    m_spatial.min_overlap * m_root_area) {
                Split s = spatial_split(refs, box);
                if (s.cost < best.cost && double(s.grown) <= budget) best = s;
            }
            float area = box.half_area();
            float leaf_cost = area * blocks(n);
            float split_cost = m_settings.traversal_cost * area + best.cost;
            if (n <= max_leaf && (best.kind == SplitKind::None || leaf_cost <= split_cost))
                return make_leaf(refs, index, out);
        }
        Refs left, right;
        if (best.kind == SplitKind::Object) partition_object(refs, best, left, right);
        if (best.kind == SplitKind::Spatial) partition_spatial(refs, best, left, right);
        if (left.empty() || right.empty()) {
            if (n <= max_leaf) return make_leaf(refs, index, out);
            left.clear();
            right.clear();
            median_partition(refs, box, left, right);
        }
        const size_t grown = left.size() + right.size() - n;
        refs = Refs();  // freed before the children are built
        budget = std::max(0.0, budget - double(grown));
        double left_budget = budget * double(left.size()) / double(left.size() + right.size());
        double right_budget = budget - left_budget;
        Box lbox, rbox;
        for (const Ref& p : left) lbox.add(p);
        for (const Ref& p : right) rbox.add(p);

        if (left.size() + right.size() > kParallelThreshold && take_thread()) {
            // The right subtree on another thread into a tree of its own, appended afterwards:
            // the same nodes in the same order as a sequential build.
            Subtree sub;
            std::thread worker([&, rb = right_budget] {
                build_node(std::move(right), rbox, rb, depth + 1, sub);
            });
            uint32_t l = static_cast<uint32_t>(out.nodes.size());
            build_node(std::move(left), lbox, left_budget, depth + 1, out);
            worker.join();
            ++m_spare_threads;
            auto node_base = static_cast<uint32_t>(out.nodes.size());
            auto ref_base = static_cast<uint32_t>(out.refs.size());
            for (BinaryNode node : sub.nodes) {
                if (node.count > 0) {
                    node.first += ref_base;
                } else {
                    node.first += node_base;
                    node.right += node_base;
                }
                out.nodes.push_back(node);
            }
            out.refs.insert(out.refs.end(), sub.refs.begin(), sub.refs.end());
            out.nodes[index].first = l;
            out.nodes[index].right = node_base;
        } else {
            uint32_t l = static_cast<uint32_t>(out.nodes.size());
            build_node(std::move(left), lbox, left_budget, depth + 1, out);
            uint32_t r = static_cast<uint32_t>(out.nodes.size());
            build_node(std::move(right), rbox, right_budget, depth + 1, out);
            out.nodes[index].first = l;
            out.nodes[index].right = r;
        }
        out.nodes[index].count = 0;
    }

    bool take_thread() {
        int n = m_spare_threads.load();
        while (n > 0)
            if (m_spare_threads.compare_exchange_weak(n, n - 1)) return true;
        return false;
    }

    const BuildSettings& m_settings;
    const SpatialSettings& m_spatial;
    const SplitReferenceFn& m_split;
    float m_root_area = 0;
    std::atomic<int> m_spare_threads{0};
};

}  // namespace

std::vector<BinaryNode> build_spatial_bvh(BuildPrims& prims, const BuildSettings& settings,
                                          const SpatialSettings& spatial,
                                          const SplitReferenceFn& split) {
    if (prims.empty()) return {};
    Subtree tree = SpatialBuilder(settings, spatial, split).build(prims);
    prims.reserve(tree.refs.size());
    for (const Ref& r : tree.refs) {
        BuildPrim p;
        for (int k = 0; k < 3; ++k) {
            p.lo[k] = r.lo[k];
            p.hi[k] = r.hi[k];
        }
        p.id = r.id;
        prims.push_back(p);
    }
    return std::move(tree.nodes);
}

void split_triangle_bounds(const Point3f& a, const Point3f& b, const Point3f& c,
                           const Bounds3f& box, int axis, float pos, Bounds3f* left,
                           Bounds3f* right) {
    // Plain arrays: Point3f's operator[] selects by branches, and this runs for every
    // reference in every spatial bin it crosses.
    const float v[3][3] = {{a.x, a.y, a.z}, {b.x, b.y, b.z}, {c.x, c.y, c.z}};
    float llo[3] = {kInfinity, kInfinity, kInfinity}, lhi[3] = {-kInfinity, -kInfinity, -kInfinity};
    float rlo[3] = {kInfinity, kInfinity, kInfinity}, rhi[3] = {-kInfinity, -kInfinity, -kInfinity};
    auto extend = [](float* lo, float* hi, const float* p) {
        for (int k = 0; k < 3; ++k) {
            lo[k] = std::min(lo[k], p[k]);
            hi[k] = std::max(hi[k], p[k]);
        }
    };
    for (int e = 0; e < 3; ++e) {
        const float* p = v[e];
        const float* q = v[e == 2 ? 0 : e + 1];
        float pa = p[axis], qa = q[axis];
        if (pa <= pos) extend(llo, lhi, p);
        if (pa >= pos) extend(rlo, rhi, p);
        if ((pa < pos && qa > pos) || (pa > pos && qa < pos)) {
            // Where the edge crosses the plane, exactly on it along the axis; the other two
            // coordinates carry a few ulps of rounding, so the point is widened by that much.
            float t = (pos - pa) / (qa - pa);
            float lo[3], hi[3];
            for (int k = 0; k < 3; ++k) {
                float x = p[k] + (q[k] - p[k]) * t;
                float err = 4 * kFloatEpsilon * (std::fabs(p[k]) + std::fabs(q[k]));
                lo[k] = std::max(std::min(p[k], q[k]), x - err);
                hi[k] = std::min(std::max(p[k], q[k]), x + err);
            }
            lo[axis] = hi[axis] = pos;
            extend(llo, lhi, lo);
            extend(llo, lhi, hi);
            extend(rlo, rhi, lo);
            extend(rlo, rhi, hi);
        }
    }
    for (int k = 0; k < 3; ++k) {
        left->min[k] = std::max(llo[k], box.min[k]);
        left->max[k] = std::min(lhi[k], box.max[k]);
        right->min[k] = std::max(rlo[k], box.min[k]);
        right->max[k] = std::min(rhi[k], box.max[k]);
    }
}

}  // namespace lucent
