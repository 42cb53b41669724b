// SPDX-License-Identifier: MIT
// Interrupted and resumed renders: a time limit or Ctrl-C writes the image so far and a
// checkpoint, --resume ends with the image of a render never stopped (whatever the thread
// counts), a second Ctrl-C ends at once and leaves earlier files whole, and a checkpoint that
// does not fit (or is of another version) is refused.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "cli_fixture.h"
#include "lucent/io/image_io.h"
#include "test_helpers.h"

namespace lucent {
namespace {
namespace fs = std::filesystem;
using testing::contains;
using testing::read_file;
using testing::RunResult;
using testing::write_file;

// A path-traced scene of 512 samples a pixel (16 passes of 32): long enough to stop in between.
const std::string kScene = testing::path_traced_scene("{integrator: path, spp: 512}");

class ResumeCli : public testing::CliTest {
protected:
    void SetUp() override {
        testing::CliTest::SetUp();
        write_file(m_work / "scene.yaml", kScene);
    }
    // The image's bits, from a PFM output.
    uint64_t hash_of(const std::string& name) {
        return read_image((m_work / name).string()).hash();
    }
    // Starts `lucent ARGS...` in the working folder without waiting; stderr to err.txt.
    pid_t spawn(const std::vector<std::string>& args) {
        pid_t pid = ::fork();
        if (pid == 0) {
            if (::chdir(m_work.c_str()) != 0) ::_exit(127);
            int err = ::open((m_root / "err.txt").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
            ::dup2(err, STDERR_FILENO);
            std::vector<char*> argv{const_cast<char*>("lucent")};
            for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
            argv.push_back(nullptr);
            ::execv(LUCENT_BINARY, argv.data());
            ::_exit(127);
        }
        return pid;
    }
    // Waits until the process renders on more than one thread (its handlers are in place by
    // then); false if it ended first.
    static bool wait_for_render(pid_t pid) {
        auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
        while (std::chrono::steady_clock::now() < deadline) {
            std::error_code ec;
            int threads = 0;
            for (auto it = fs::directory_iterator("/proc/" + std::to_string(pid) + "/task", ec);
                 !ec && it != fs::directory_iterator(); it.increment(ec))
                ++threads;
            if (threads > 1) return true;
            int status = 0;
            if (::waitpid(pid, &status, WNOHANG) == pid) return false;
            std::this_thread::sleep_for(std::chrono::microseconds(200));
        }
        return false;
    }
    static int exit_code(pid_t pid) {
        int status = 0;
        ::waitpid(pid, &status, 0);
        return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    }
};

TEST_F(ResumeCli, TimeLimitWritesTheImageSoFarAndResumeFinishesIt) {
    ASSERT_EQ(run("render scene.yaml -o whole.pfm -q --threads 2").exit_code, 0);
    RunResult stopped = run("render scene.yaml -o part.pfm --time-limit 0.000001 --threads 2");
    ASSERT_EQ(stopped.exit_code, 0) << stopped.err;
    EXPECT_TRUE(contains(stopped.err, "time limit reached after 1 passes, 6.2% of the samples"))
        << stopped.err;
    EXPECT_TRUE(fs::exists(m_work / "part.pfm.checkpoint"));
    EXPECT_NE(hash_of("part.pfm"), hash_of("whole.pfm"));  // a sixteenth of the samples
    // Resumed on another thread count, in two steps: the uninterrupted image, bit for bit.
    ASSERT_EQ(run("render scene.yaml -o part.pfm --resume --time-limit 0.000001 --threads 1 -q")
                  .exit_code,
              0);
    RunResult resumed = run("render scene.yaml -o part.pfm --resume --threads 1 -q");
    ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
    EXPECT_EQ(hash_of("part.pfm"), hash_of("whole.pfm"));
    EXPECT_FALSE(fs::exists(m_work / "part.pfm.checkpoint"));  // done with
}

TEST_F(ResumeCli, CtrlCStopsAtAPassWithExit130AndResumes) {
    ASSERT_EQ(run("render scene.yaml -o whole.pfm -q --threads 2").exit_code, 0);
    pid_t pid = spawn({"render", "scene.yaml", "-o", "stopped.pfm", "--threads", "2", "-q"});
    ASSERT_TRUE(wait_for_render(pid));
    ::kill(pid, SIGINT);
    EXPECT_EQ(exit_code(pid), 130);
    std::string err = read_file(m_root / "err.txt");
    EXPECT_TRUE(contains(err, "interrupted after")) << err;
    ASSERT_TRUE(fs::exists(m_work / "stopped.pfm"));
    ASSERT_TRUE(fs::exists(m_work / "stopped.pfm.checkpoint"));
    RunResult resumed = run("render scene.yaml -o stopped.pfm --resume --threads 1 -q");
    ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
    EXPECT_EQ(hash_of("stopped.pfm"), hash_of("whole.pfm"));
}

TEST_F(ResumeCli, CtrlCEndsAnSppmRenderAtAnIterationWithItsImageAndNoCheckpoint) {
    // path_traced_scene's background lights it; iterations enough never to end by themselves.
    write_file(m_work / "sppm.yaml",
               testing::path_traced_scene("{integrator: sppm, spp: 1000000, photons: 20000}"));
    pid_t pid = spawn({"render", "sppm.yaml", "-o", "sppm.pfm", "--threads", "2", "-q"});
    ASSERT_TRUE(wait_for_render(pid));
    ::kill(pid, SIGINT);
    EXPECT_EQ(exit_code(pid), 130);
    std::string err = read_file(m_root / "err.txt");
    EXPECT_TRUE(contains(err, "of 1000000 sppm iterations: sppm.pfm holds their image")) << err;
    EXPECT_NO_THROW(read_image((m_work / "sppm.pfm").string()));
    EXPECT_FALSE(fs::exists(m_work / "sppm.pfm.checkpoint"));
}

TEST_F(ResumeCli, SecondCtrlCEndsAtOnceAndLeavesEarlierFilesWhole) {
    ASSERT_EQ(run("render scene.yaml -o out.png --spp 1 -q").exit_code, 0);
    const std::string before = read_file(m_work / "out.png");
    // Passes of 512 samples a pixel: the second signal comes well within the first's pass.
    pid_t pid = spawn(
        {"render", "scene.yaml", "-o", "out.png", "--threads", "2", "--spp", "8192", "-q"});
    ASSERT_TRUE(wait_for_render(pid));
    ::kill(pid, SIGINT);
    // Signals of one kind do not queue: the second must come after the first was handled.
    auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (!contains(read_file(m_root / "err.txt"), "stopping at the end") &&
           std::chrono::steady_clock::now() < deadline)
        std::this_thread::sleep_for(std::chrono::microseconds(200));
    ::kill(pid, SIGINT);
    EXPECT_EQ(exit_code(pid), 130);
    EXPECT_TRUE(contains(read_file(m_root / "err.txt"), "stopped at once"));
    // Either the earlier image, untouched, or a whole new one: never a torn file.
    std::string after = read_file(m_work / "out.png");
    if (after != before) {
        EXPECT_NO_THROW(read_image((m_work / "out.png").string()));
    }
}

TEST_F(ResumeCli, ACheckpointThatDoesNotFitIsRefused) {
    RunResult none = run("render scene.yaml -o x.pfm --resume");
    EXPECT_EQ(none.exit_code, 1);
    EXPECT_TRUE(contains(none.err, "x.pfm.checkpoint: error: no checkpoint")) << none.err;
    EXPECT_FALSE(fs::exists(m_work / "x.pfm"));

    ASSERT_EQ(run("render scene.yaml -o x.pfm --time-limit 0.000001 -q").exit_code, 0);
    RunResult other = run("render scene.yaml -o x.pfm --resume --spp 256");
    EXPECT_EQ(other.exit_code, 1);
    EXPECT_TRUE(contains(other.err, "made with other options")) << other.err;

    write_file(m_work / "scene.yaml", kScene + "# an edit\n");
    RunResult edited = run("render scene.yaml -o x.pfm --resume");
    EXPECT_EQ(edited.exit_code, 1);
    EXPECT_TRUE(contains(edited.err, "another scene")) << edited.err;
    write_file(m_work / "scene.yaml", kScene);

    // Another version (the 4 bytes after the 8-byte magic) is named, not taken for corrupt:
    // an older version's checksum was computed otherwise.
    std::string bytes = read_file(m_work / "x.pfm.checkpoint");
    std::string older = bytes;
    older[8] = 2;
    write_file(m_work / "x.pfm.checkpoint", older);
    RunResult version = run("render scene.yaml -o x.pfm --resume");
    EXPECT_EQ(version.exit_code, 1);
    EXPECT_TRUE(contains(version.err, "checkpoint version 2 (this Lucent reads 3)")) << version.err;

    bytes[bytes.size() / 2] ^= 0x5a;
    write_file(m_work / "x.pfm.checkpoint", bytes);
    RunResult corrupt = run("render scene.yaml -o x.pfm --resume");
    EXPECT_EQ(corrupt.exit_code, 1);
    EXPECT_TRUE(contains(corrupt.err, "corrupt")) << corrupt.err;
}

}  // namespace
}  // namespace lucent
