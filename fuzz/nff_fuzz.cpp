// SPDX-License-Identifier: MIT
// libFuzzer target: NFF text through parse_nff.
#include <string>

#include "fuzz_input.h"
#include "lucent/io/nff_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    std::string text(reinterpret_cast<const char*>(data), size);
    return lucent::fuzz::run_reader([&] { lucent::parse_nff(text, "fuzz.nff"); });
}
