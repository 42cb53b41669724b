// SPDX-License-Identifier: MIT
// xxHash compiled in (XXH_INLINE_ALL): no library to load at start-up.
#include "lucent/core/hash.h"

#define XXH_INLINE_ALL
#if defined(__AVX512F__)
// XXH3 gives the same value on every instruction set; its AVX-512 path trips GCC 12's false
// "may be used uninitialized" warnings, and AVX2 hashes as fast as memory is read.
#define XXH_VECTOR 2  // XXH_AVX2
#endif
#include <xxhash.h>

namespace lucent {

uint64_t hash_bytes(const void* data, size_t size) { return XXH3_64bits(data, size); }

namespace {
XXH3_state_t* state_of(unsigned char* storage) { return reinterpret_cast<XXH3_state_t*>(storage); }
}  // namespace

StreamHash::StreamHash() {
    static_assert(sizeof(XXH3_state_t) <= sizeof m_state && alignof(XXH3_state_t) <= 64,
                  "room for xxHash's state");
    XXH3_INITSTATE(state_of(m_state));
    XXH3_64bits_reset(state_of(m_state));
}

void StreamHash::add(const void* data, size_t size) {
    XXH3_64bits_update(state_of(m_state), data, size);
}

uint64_t StreamHash::value() const {
    return XXH3_64bits_digest(reinterpret_cast<const XXH3_state_t*>(m_state));
}

}  // namespace lucent
