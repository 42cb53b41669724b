// SPDX-License-Identifier: MIT
// Whole-file reads and atomic writes, with errors that name the file.
#pragma once

#include <fstream>
#include <string>
#include <string_view>

namespace lucent {

/// The file's contents; throws Error naming the path if it cannot be read.
std::string read_text_file(const std::string& path);

/// A file's contents, mapped into memory where it is a regular file (no copy, and no fresh
/// memory to fill: the pages are the file cache's), else read (a pipe, an empty file, or where
/// mapping fails). The file must not shrink while it is mapped.
class FileText {
public:
    /// Throws Error naming the path if it cannot be read, as read_text_file does.
    explicit FileText(const std::string& path);
    ~FileText();
    FileText(const FileText&) = delete;
    FileText& operator=(const FileText&) = delete;

    std::string_view view() const { return m_view; }

private:
    void* m_map = nullptr;
    size_t m_mapped = 0;
    std::string m_read;  ///< The contents, when not mapped.
    std::string_view m_view;
};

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
