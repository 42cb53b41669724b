// SPDX-License-Identifier: MIT
// libFuzzer target: an EXR file through read_exr (R, G, B or Y; OpenEXR's C library, or its C++
// library's RGBA interface for B44 and DWA) and read_exr_data (string attributes and a UINT
// channel, as checkpoints and a farm's parts are read).
#include "fuzz_input.h"
#include "lucent/core/memory_budget.h"
#include "lucent/io/exr_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    // As with --max-memory 512M: a few bytes may describe (and PIZ or ZIP may truly hold) an
    // image of 2^28 pixels, which the memory check refuses beyond the limit.
    static const bool limited = (lucent::set_memory_limit(uint64_t(512) << 20), true);
    (void)limited;
    std::string path = lucent::fuzz::input_file(data, size, "exr");
    lucent::fuzz::run_reader([&] { lucent::read_exr(path); });
    return lucent::fuzz::run_reader([&] { lucent::read_exr_data(path, {"C"}); });
}
