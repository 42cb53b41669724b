// SPDX-License-Identifier: MIT
// The fuzzers' seeds (fuzz/corpus/READER) and any input that once crashed a reader
// (tests/data/fuzz/READER) go through the readers here, in the normal build: each is read or
// refused with lucent::Error, never another exception or a crash.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "lucent/core/error.h"
#include "lucent/io/exr_io.h"
#include "lucent/io/file_io.h"
#include "lucent/io/mesh_reader.h"
#include "lucent/io/nff_reader.h"
#include "lucent/io/yaml_reader.h"

namespace lucent {
namespace {
namespace fs = std::filesystem;

std::vector<fs::path> inputs(const std::string& reader) {
    std::vector<fs::path> files;
    for (const char* folder : {"fuzz/corpus/", "tests/data/fuzz/"}) {
        fs::path dir = fs::path(LUCENT_SOURCE_DIR) / folder / reader;
        if (!fs::is_directory(dir)) continue;
        for (const auto& entry : fs::directory_iterator(dir)) files.push_back(entry.path());
    }
    return files;
}

// Reads every input of the reader and returns how many there were.
template <typename Read>
size_t read_all(const std::string& reader, Read&& read) {
    std::vector<fs::path> files = inputs(reader);
    for (const fs::path& file : files) {
        try {
            read(file.string());
        } catch (const Error&) {
            // The answer to bad input.
        } catch (const std::exception& e) {
            ADD_FAILURE() << file << ": " << e.what();
        }
    }
    return files.size();
}

TEST(FuzzCorpus, NffInputsAreReadOrRefused) {
    EXPECT_GT(read_all("nff", [](const std::string& f) { parse_nff(read_text_file(f), f); }), 0u);
}

TEST(FuzzCorpus, YamlInputsAreReadOrRefused) {
    EXPECT_GT(read_all("yaml", [](const std::string& f) { read_yaml_scene(f); }), 0u);
}

TEST(FuzzCorpus, ObjInputsAreReadOrRefused) {
    EXPECT_GT(read_all("obj", [](const std::string& f) { read_mesh(f); }), 0u);
}

TEST(FuzzCorpus, PlyInputsAreReadOrRefused) {
    EXPECT_GT(read_all("ply", [](const std::string& f) { read_any_mesh(f); }), 0u);
}

TEST(FuzzCorpus, ExrInputsAreReadOrRefused) {
    EXPECT_GT(read_all("exr", [](const std::string& f) { read_exr(f); }), 0u);
    EXPECT_GT(read_all("exr", [](const std::string& f) { read_exr_data(f, {"C"}); }), 0u);
}

}  // namespace
}  // namespace lucent
