// SPDX-License-Identifier: MIT
// libFuzzer target: YAML scene text through parse_yaml_scene (includes resolve beside /tmp).
#include <string>
#include <vector>

#include "fuzz_input.h"
#include "lucent/io/yaml_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    std::string text(reinterpret_cast<const char*>(data), size);
    std::vector<std::string> warnings;
    return lucent::fuzz::run_reader(
        [&] { lucent::parse_yaml_scene(text, "/tmp/lucent-fuzz.yaml", &warnings); });
}
