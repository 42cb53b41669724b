// SPDX-License-Identifier: MIT
// The fixture of the tests that run the `lucent` binary: each test gets a fresh, empty working
// folder, with the program's stdout and stderr captured beside it, so the folder holds only
// what the program wrote.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <string>

namespace lucent::testing {

/// A one-sphere NFF scene, lit, of 8x8 pixels unless the command line says otherwise.
inline const char* const kOneSphereNff =
    "b 0.1 0.2 0.3\n"
    "v\n"
    "from 0 0 5\n"
    "at 0 0 0\n"
    "up 0 1 0\n"
    "angle 45\n"
    "hither 0.01\n"
    "resolution 8 8\n"
    "l 2 2 5\n"
    "f 1 0.5 0.25 0.8 0.2 20 0 1\n"
    "s 0 0 0 1\n";

/// A small path-traced YAML scene (a glass sphere on a diffuse disk under a sky-blue
/// background) with the given `render:` map, e.g. "{integrator: path, spp: 64}".
inline std::string path_traced_scene(const std::string& render) {
    return "camera: {from: [0, 1, 4], at: [0, 0.5, 0], resolution: [40, 30]}\n"
           "background: [0.6, 0.7, 0.9]\n"
           "render: " + render + "\n"
           "materials:\n"
           "  - {name: m, type: diffuse, color: 0.5}\n"
           "  - {name: g, type: dielectric, ior: 1.5}\n"
           "shapes:\n"
           "  - {type: disk, center: [0, 0, 0], normal: [0, 1, 0], radius: 3, material: m}\n"
           "  - {type: sphere, center: [0, 0.5, 0], radius: 0.5, material: g}\n";
}

/// How a run of the binary ended.
struct RunResult {
    int exit_code = -1;
    std::string out, err;
};

inline std::string read_file(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

inline void write_file(const std::filesystem::path& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary);
    out << text;
}

/// Base of the CLI test suites: run() starts `lucent ARGS` inside m_work.
class CliTest : public ::testing::Test {
protected:
    void SetUp() override {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        m_root = std::filesystem::temp_directory_path() /
                 ("lucent-" + std::string(info->test_suite_name()) + "-" +
                  std::to_string(::getpid()) + "-" + info->name());
        std::filesystem::remove_all(m_root);
        m_work = m_root / "work";
        std::filesystem::create_directories(m_work);
    }

    void TearDown() override {
        std::error_code ec;
        std::filesystem::remove_all(m_root, ec);
    }

    RunResult run(const std::string& args) {
        std::filesystem::path out = m_root / "stdout.txt", err = m_root / "stderr.txt";
        std::string command = "cd '" + m_work.string() + "' && '" LUCENT_BINARY "' " + args +
                              " >'" + out.string() + "' 2>'" + err.string() + "'";
        int status = std::system(command.c_str());
        RunResult r;
        if (status != -1 && WIFEXITED(status)) r.exit_code = WEXITSTATUS(status);
        r.out = read_file(out);
        r.err = read_file(err);
        return r;
    }

    /// Names of the entries in the working folder.
    std::set<std::string> listing() const {
        std::set<std::string> names;
        for (const auto& entry : std::filesystem::directory_iterator(m_work))
            names.insert(entry.path().filename().string());
        return names;
    }

    std::filesystem::path m_root, m_work;
};

}  // namespace lucent::testing
