// SPDX-License-Identifier: MIT
// `mpirun -n 3 lucent render ...` gives the one-process image's hash, for the Whitted scene and
// for a path-traced, Gaussian-filtered one; skipped with a message where mpirun is absent or
// Lucent was built without MPI.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "cli_fixture.h"
#include "lucent/io/image_io.h"
#include "test_helpers.h"

namespace lucent {
namespace {
namespace fs = std::filesystem;
using testing::contains;
using testing::RunResult;
using testing::write_file;

class MpiCli : public testing::CliTest {
protected:
    void SetUp() override {
        testing::CliTest::SetUp();
        if (std::system("command -v mpirun >/dev/null 2>&1") != 0)
            GTEST_SKIP() << "mpirun is not installed (apt install openmpi-bin libopenmpi-dev)";
        if (!contains(run("--version").out, "with MPI"))
            GTEST_SKIP() << "this lucent was built without MPI";
        fs::copy_file(fs::path(LUCENT_SOURCE_DIR) / "scenes/whitted.yaml", m_work / "whitted.yaml");
        write_file(m_work / "path.yaml",
                   testing::path_traced_scene("{integrator: path, spp: 32, filter: gaussian}"));
    }
    // `mpirun -n N lucent ARGS` in the working folder. OpenMPI keeps some memory to the end of
    // the process, which a LeakSanitizer build would report as ours.
    RunResult mpirun(int ranks, const std::string& args) {
        std::string root = ::geteuid() == 0 ? " --allow-run-as-root" : "";
        std::string command = "cd '" + m_work.string() + "' && ASAN_OPTIONS=detect_leaks=0 mpirun -n " +
                              std::to_string(ranks) + " --oversubscribe" + root + " '" +
                              LUCENT_BINARY "' " + args + " >'" + (m_root / "out.txt").string() +
                              "' 2>'" + (m_root / "err.txt").string() + "'";
        int status = std::system(command.c_str());
        RunResult r;
        r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
        r.out = testing::read_file(m_root / "out.txt");
        r.err = testing::read_file(m_root / "err.txt");
        return r;
    }
    uint64_t hash_of(const std::string& name) { return read_image((m_work / name).string()).hash(); }
};

TEST_F(MpiCli, ThreeRanksGiveTheOneProcessImage) {
    for (const char* scene : {"whitted.yaml", "path.yaml"}) {
        const std::string flags = std::string(scene) == "whitted.yaml" ? " --width 160" : "";
        ASSERT_EQ(run(std::string("render ") + scene + " -q -o one.pfm" + flags).exit_code, 0);
        RunResult r = mpirun(3, std::string("render ") + scene + " -o mpi.pfm --threads 1" + flags);
        ASSERT_EQ(r.exit_code, 0) << r.err;
        EXPECT_EQ(hash_of("mpi.pfm"), hash_of("one.pfm")) << scene;
        // The report: each worker's tiles and time, and the balance.
        EXPECT_TRUE(contains(r.err, "rank 1") && contains(r.err, "rank 2")) << r.err;
        EXPECT_TRUE(contains(r.err, "balance")) << r.err;
    }
}

TEST_F(MpiCli, EveryFrameOfAnAnimationIsTheOneProcessImage) {
    // A ball that rolls from x = 1 to x = -1 over frames 1 and 2.
    write_file(m_work / "anim.yaml",
               "animation: {frames: [1, 2]}\n" +
                   testing::path_traced_scene("{integrator: path, spp: 16}") +
                   "  - {type: sphere, center: [1, 0.3, 0], radius: 0.3, material: m,\n"
                   "     transform_keys: [{frame: 1, transform: {translate: [0, 0, 0]}},\n"
                   "                      {frame: 2, transform: {translate: [-2, 0, 0]}}]}\n");
    ASSERT_EQ(run("render anim.yaml -q -o one#.pfm").exit_code, 0);
    RunResult r = mpirun(2, "render anim.yaml -o mpi#.pfm --threads 1");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(contains(r.err, "2 frames rendered")) << r.err;
    for (const char* f : {"1", "2"})
        EXPECT_EQ(hash_of(std::string("mpi") + f + ".pfm"), hash_of(std::string("one") + f + ".pfm"))
            << "frame " << f;
    EXPECT_NE(hash_of("one1.pfm"), hash_of("one2.pfm"));
}

TEST_F(MpiCli, PartsAndResumeDoNotApplyUnderMpirun) {
    RunResult r = mpirun(2, "render whitted.yaml -o x.exr --part 1/2");
    EXPECT_NE(r.exit_code, 0);
    EXPECT_TRUE(contains(r.err, "under mpirun")) << r.err;
    EXPECT_FALSE(fs::exists(m_work / "x.exr"));
}

}  // namespace
}  // namespace lucent
