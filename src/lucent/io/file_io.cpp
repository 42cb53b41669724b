// SPDX-License-Identifier: MIT
// Whole-file reads, extension checks, and writes by temporary file and rename.
#include "lucent/io/file_io.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "lucent/core/error.h"

namespace lucent {
namespace fs = std::filesystem;

namespace {

void refuse_directory(const std::string& path) {
    std::error_code ec;
    if (fs::is_directory(path, ec))
        throw Error(SourceLoc{path, 0, 0}, "is a directory, not a scene file");
}

}  // namespace

std::ifstream open_input_file(const std::string& path, size_t* size) {
    std::error_code ec;
    refuse_directory(path);
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(SourceLoc{path, 0, 0}, std::string("cannot open: ") + std::strerror(errno));
    auto bytes = fs::is_regular_file(path, ec) ? fs::file_size(path, ec) : 0;
    *size = ec ? 0 : static_cast<size_t>(bytes);
    return in;
}

std::string read_text_file(const std::string& path) {
    size_t size = 0;
    std::ifstream in = open_input_file(path, &size);
    // Sized from the file: a string stream grows by doubling and is then copied, three times
    // the file at the peak (most of the memory of a big NFF scene). Pipes have no size.
    std::string text;
    if (size > 0) {
        text.resize(size);
        in.read(text.data(), static_cast<std::streamsize>(size));
        text.resize(static_cast<size_t>(in.gcount()));
    }
    if (in) {
        std::ostringstream rest;  // what a file that grew meanwhile, or a pipe, holds beyond
        rest << in.rdbuf();
        text += rest.str();
    }
    if (in.bad()) throw Error(SourceLoc{path, 0, 0}, "read error");
    return text;
}

FileText::FileText(const std::string& path) {
    refuse_directory(path);
    int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0)
        throw Error(SourceLoc{path, 0, 0}, std::string("cannot open: ") + std::strerror(errno));
    struct stat st {};
    if (::fstat(fd, &st) == 0 && S_ISREG(st.st_mode) && st.st_size > 0) {
        // Populated at once: the kernel maps the cached pages in one pass instead of a fault
        // each.
        void* p = ::mmap(nullptr, size_t(st.st_size), PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd, 0);
        if (p != MAP_FAILED) {
            m_map = p;
            m_mapped = size_t(st.st_size);
            m_view = std::string_view(static_cast<const char*>(p), m_mapped);
        }
    }
    ::close(fd);
    if (!m_map) {
        m_read = read_text_file(path);
        m_view = m_read;
    }
}

FileText::~FileText() {
    if (m_map) ::munmap(m_map, m_mapped);
}

std::string lower_extension(const std::string& path) {
    std::string ext = fs::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext;
}

void check_output_path(const std::string& path) {
    std::error_code ec;
    if (fs::is_directory(path, ec))
        throw Error(SourceLoc{path, 0, 0}, "output path is a directory");
    fs::path parent = fs::path(path).parent_path();
    if (parent.empty()) parent = ".";
    if (!fs::is_directory(parent, ec))
        throw Error(SourceLoc{path, 0, 0}, "output folder '" + parent.string() + "' does not exist");
    if (::access(parent.c_str(), W_OK) != 0)
        throw Error(SourceLoc{path, 0, 0}, "output folder '" + parent.string() + "' is not writable");
}

void write_file_atomically(const std::string& path, std::string_view bytes) {
    // A hidden name in the same folder: rename is atomic only within one file system.
    std::random_device rd;
    fs::path p(path);
    std::string tmp = (p.parent_path() / ("." + p.filename().string() + ".tmp" +
                                          std::to_string(::getpid()) + "-" +
                                          std::to_string(rd() % 1000000)))
                          .string();
    std::FILE* f = std::fopen(tmp.c_str(), "wb");
    if (!f) throw Error(SourceLoc{path, 0, 0}, std::string("cannot write: ") + std::strerror(errno));
    bool ok = std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size();
    ok = (std::fclose(f) == 0) && ok;
    if (!ok) {
        std::remove(tmp.c_str());
        throw Error(SourceLoc{path, 0, 0}, "write failed (disk full?)");
    }
    std::error_code ec;
    fs::rename(tmp, path, ec);
    if (ec) {
        fs::remove(tmp, ec);
        throw Error(SourceLoc{path, 0, 0}, "cannot write: " + ec.message());
    }
}

}  // namespace lucent
