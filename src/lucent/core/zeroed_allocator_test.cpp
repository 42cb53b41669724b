// SPDX-License-Identifier: MIT
// The zeroed allocator: the per-pixel types that use it are all zero bits by default, and its
// vectors come out zero at every size, small (calloc) and large (mmap), even where the memory
// was used before.
#include "lucent/core/zeroed_allocator.h"

#include <gtest/gtest.h>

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

TEST(ZeroedAllocator, PixelTypesDefaultToZeroBits) {
    EXPECT_TRUE(is_zero_bits(PixelSum()));
    EXPECT_TRUE(is_zero_bits(PixelProgress()));
    EXPECT_TRUE(is_zero_bits(PixelSpread()));
    EXPECT_TRUE(is_zero_bits(Color()));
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
