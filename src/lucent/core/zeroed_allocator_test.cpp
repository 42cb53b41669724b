// SPDX-License-Identifier: MIT
// The zeroed allocator: all-zero bytes hold the default value of the per-pixel types that use it,
// and its vectors come out zero at every size, small (calloc) and large (mmap), even where the
// memory was used before.
#include "lucent/core/zeroed_allocator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "lucent/render/distribution.h"
#include "lucent/render/film.h"

namespace lucent {
namespace {

template <typename T>
bool is_zero_bits(const T& value) {
    unsigned char bytes[sizeof(T)];
    std::memcpy(bytes, &value, sizeof(T));
    for (unsigned char b : bytes)
        if (b) return false;
    return true;
}

// An object whose bytes are all zero, as the allocator hands them out.
template <typename T>
T zero_bits() {
    T value;
    std::memset(static_cast<void*>(&value), 0, sizeof(T));
    return value;
}

// What the allocator relies on: all-zero bytes hold each type's default value (padding bytes,
// which a default-constructed object leaves unset, do not matter).
TEST(ZeroedAllocator, ZeroBitsHoldThePixelTypesDefaults) {
    EXPECT_TRUE(zero_bits<PixelSum>() == PixelSum());
    const PixelProgress p = zero_bits<PixelProgress>(), dp;
    EXPECT_EQ(p.taken, dp.taken);
    EXPECT_EQ(p.done, dp.done);
    const PixelSpread s = zero_bits<PixelSpread>(), ds;
    EXPECT_EQ(s.n, ds.n);
    EXPECT_EQ(std::signbit(s.mean), std::signbit(ds.mean));
    EXPECT_EQ(s.mean, ds.mean);
    EXPECT_EQ(s.m2, ds.m2);
    const Color c = zero_bits<Color>(), dc;
    EXPECT_TRUE(c.r == dc.r && c.g == dc.g && c.b == dc.b);
}

TEST(ZeroedAllocator, VectorsAreZeroAtEverySize) {
    for (size_t n : {size_t(1), size_t(1000), size_t(40000), size_t(300000)}) {
        for (int round = 0; round < 3; ++round) {
            // Dirty the heap first, so that reused memory would show.
            {
                ZeroedVector<PixelSum> dirty(n);
                for (PixelSum& p : dirty) p.add(Color(1, 2, 3), 0.5f);
            }
            ZeroedVector<PixelSum> v(n);
            ASSERT_EQ(v.size(), n);
            for (const PixelSum& p : v) ASSERT_TRUE(is_zero_bits(p)) << n;
            ZeroedVector<PixelSum> copy = v;  // copies construct their elements
            ASSERT_TRUE(copy == v);
        }
    }
}

}  // namespace
}  // namespace lucent
