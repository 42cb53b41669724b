// SPDX-License-Identifier: MIT
// A hash set of vertex indices for welding shared corners: 4 bytes a slot, at most half full,
// open addressing with linear probing. The vertices themselves stay in the caller's arrays.
#pragma once

#include <bit>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace lucent {

class IndexTable {
public:
    /// Looks for a vertex equal to `candidate` (the vertex just appended, at that index):
    /// returns the earlier one's index, or records candidate and returns it. hash_of(i) hashes
    /// vertex i, same(i, j) compares two; both see the caller's arrays.
    template <class HashOf, class Same>
    uint32_t find_or_insert(uint32_t candidate, const HashOf& hash_of, const Same& same) {
        if (2 * (m_used + 1) > m_slots.size()) grow(hash_of);
        size_t mask = m_slots.size() - 1;
        for (size_t s = hash_of(candidate) & mask;; s = (s + 1) & mask) {
            uint32_t held = m_slots[s];
            if (held == kEmpty) {
                m_slots[s] = candidate;
                ++m_used;
                return candidate;
            }
            if (same(held, candidate)) return held;
        }
    }

    size_t size() const { return m_used; }

private:
    static constexpr uint32_t kEmpty = 0xFFFFFFFFu;

    template <class HashOf>
    void grow(const HashOf& hash_of) {
        std::vector<uint32_t> old(m_slots.size() < 16 ? 32 : 2 * m_slots.size(), kEmpty);
        old.swap(m_slots);
        size_t mask = m_slots.size() - 1;
        for (uint32_t held : old) {
            if (held == kEmpty) continue;
            size_t s = hash_of(held) & mask;
            while (m_slots[s] != kEmpty) s = (s + 1) & mask;
            m_slots[s] = held;
        }
    }

    std::vector<uint32_t> m_slots;
    size_t m_used = 0;
};

/// A hash of a few floats' bits (not their values: 0 and -0 differ, as welding must keep them).
inline uint64_t hash_float_bits(const float* v, int n) {
    uint64_t h = 0x9E3779B97F4A7C15ull;
    for (int i = 0; i < n; ++i) {
        h = (h ^ std::bit_cast<uint32_t>(v[i])) * 0xFF51AFD7ED558CCDull;
        h ^= h >> 32;
    }
    return h;
}

}  // namespace lucent
