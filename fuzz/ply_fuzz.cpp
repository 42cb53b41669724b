// SPDX-License-Identifier: MIT
// libFuzzer target: a PLY file through read_any_mesh (assimp after Lucent's check, or Lucent's
// own reader when the header declares triangle strips).
#include "fuzz_input.h"
#include "lucent/io/mesh_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    std::string path = lucent::fuzz::input_file(data, size, "ply");
    return lucent::fuzz::run_reader([&] { lucent::read_any_mesh(path); });
}
