// SPDX-License-Identifier: MIT
// libFuzzer target: an OBJ file through read_mesh (the strict check, which keeps the values of
// a file of triangles, or tinyobjloader), then again cut into eight chunks of lines whatever its
// size, so that the chunks' joins see every input too.
#include "fuzz_input.h"
#include "lucent/io/mesh_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    std::string path = lucent::fuzz::input_file(data, size, "obj");
    lucent::fuzz::run_reader([&] { lucent::read_mesh(path); });
    return lucent::fuzz::run_reader(
        [&] { lucent::read_mesh(path, nullptr, lucent::ObjParser::Chunks); });
}
