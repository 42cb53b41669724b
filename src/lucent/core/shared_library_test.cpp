// SPDX-License-Identifier: MIT
// Libraries opened on first use: found by soname, opened once, and clear errors otherwise.
#include "lucent/core/shared_library.h"

#include <gtest/gtest.h>

#include <string>

#include "lucent/core/error.h"

namespace lucent {
namespace {

TEST(SharedLibrary, OpensOnceAndFindsSymbols) {
    // zlib is always there: Lucent's PNG writer links it.
    void* z = open_shared_library("libz.so.1", "zlib1g");
    ASSERT_NE(z, nullptr);
    EXPECT_EQ(open_shared_library("libz.so.1", "zlib1g"), z);
    using Version = const char* (*)();
    Version version = nullptr;
    bind_symbol(version, z, "libz.so.1", "zlibVersion");
    ASSERT_NE(version, nullptr);
    EXPECT_EQ(version()[0], '1');  // "1.2.13" on Debian 12
}

TEST(SharedLibrary, MissingLibraryOrSymbolIsAClearError) {
    try {
        open_shared_library("liblucent-no-such-library.so.7", "lucent-no-such-package");
        FAIL() << "opened a library that does not exist";
    } catch (const Error& e) {
        const std::string m = e.message();
        EXPECT_NE(m.find("cannot load liblucent-no-such-library.so.7"), std::string::npos) << m;
        EXPECT_NE(m.find("install Debian's lucent-no-such-package"), std::string::npos) << m;
    }
    void* z = open_shared_library("libz.so.1", "zlib1g");
    try {
        shared_library_symbol(z, "libz.so.1", "lucent_no_such_function");
        FAIL() << "found a symbol that does not exist";
    } catch (const Error& e) {
        EXPECT_NE(e.message().find("libz.so.1 has no lucent_no_such_function"), std::string::npos)
            << e.message();
    }
}

}  // namespace
}  // namespace lucent
