// SPDX-License-Identifier: MIT
// Whole-file reads and hashes: sized from the file or read in pieces, every byte kept.
#include "lucent/io/file_io.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "lucent/core/error.h"
#include "lucent/core/hash.h"
#include "lucent/render/checkpoint.h"

namespace lucent {
namespace {
namespace fs = std::filesystem;

// A file of a few 64 KiB pieces and a ragged end, with bytes text readers like to change.
std::string write_test_file(const std::string& name, std::string* bytes) {
    fs::path path = fs::temp_directory_path() / ("lucent-file-io-" + name);
    bytes->clear();
    for (int i = 0; i < 200001; ++i) bytes->push_back(static_cast<char>((i * 7919) % 256));
    (*bytes)[10] = '\0';
    (*bytes)[11] = '\r';
    std::ofstream(path, std::ios::binary) << *bytes;
    return path.string();
}

TEST(FileIo, ReadTextFileKeepsEveryByte) {
    std::string bytes;
    std::string path = write_test_file("read", &bytes);
    EXPECT_EQ(read_text_file(path), bytes);
    fs::remove(path);
}

TEST(FileIo, EmptyFileReadsAsEmpty) {
    fs::path path = fs::temp_directory_path() / "lucent-file-io-empty";
    std::ofstream(path).close();
    EXPECT_EQ(read_text_file(path.string()), "");
    fs::remove(path);
}

TEST(FileIo, FileHashInPiecesIsTheHashOfTheWhole) {
    std::string bytes;
    std::string path = write_test_file("hash", &bytes);
    EXPECT_EQ(hash_file(path), hash_bytes(bytes.data(), bytes.size()));
    fs::remove(path);
    EXPECT_THROW(hash_file(path), Error);
}

}  // namespace
}  // namespace lucent
