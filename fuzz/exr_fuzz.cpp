// SPDX-License-Identifier: MIT
// libFuzzer target: an EXR file through read_exr (R, G, B or Y; OpenEXR's C library, or its C++
// library's RGBA interface for B44 and DWA) and read_exr_data (string attributes and a UINT
// channel, as checkpoints and a farm's parts are read).
#include "fuzz_input.h"
#include "lucent/io/exr_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    std::string path = lucent::fuzz::input_file(data, size, "exr");
    lucent::fuzz::run_reader([&] { lucent::read_exr(path); });
    return lucent::fuzz::run_reader([&] { lucent::read_exr_data(path, {"C"}); });
}
