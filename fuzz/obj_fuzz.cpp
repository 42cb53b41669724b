// SPDX-License-Identifier: MIT
// libFuzzer target: an OBJ file through read_mesh (the strict check, then tinyobjloader).
#include "fuzz_input.h"
#include "lucent/io/mesh_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    std::string path = lucent::fuzz::input_file(data, size, "obj");
    return lucent::fuzz::run_reader([&] { lucent::read_mesh(path); });
}
