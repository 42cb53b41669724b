// SPDX-License-Identifier: MIT
// Whole-file reads and atomic writes, with errors that name the file.
#pragma once

#include <fstream>
#include <string>
#include <string_view>

namespace lucent {

/// The file's contents; throws Error naming the path if it cannot be read.
std::string read_text_file(const std::string& path);

/// The file opened for reading in binary, and its size in *size (0 if it has none, as a pipe);
/// throws Error naming the path as read_text_file does.
std::ifstream open_input_file(const std::string& path, size_t* size);

/// The path's extension in lower case, with its dot (".obj"), or empty.
std::string lower_extension(const std::string& path);

/// Throws Error naming the path unless a file could be written there: the path is not a
/// folder, and its folder exists and is writable. Called before long work, not after.
void check_output_path(const std::string& path);

/// Writes bytes to a temporary file beside path, then renames it over path, so that readers
/// never see a half-written file; on failure nothing is left behind and Error is thrown.
void write_file_atomically(const std::string& path, std::string_view bytes);

}  // namespace lucent
