// SPDX-License-Identifier: MIT
// Integration tests of `lucent compare`: exit statuses, the threshold, bad input that writes
// nothing, and error images and JSON that can be read back.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include "lucent/io/image_io.h"
#include "cli_fixture.h"
#include "test_helpers.h"

namespace lucent {
namespace {
namespace fs = std::filesystem;
using testing::contains;
using testing::read_file;
using testing::RunResult;

// Values exact in binary, so that PFM and EXR copies compare equal and offsets are exact.
Film pattern(int w, int h, float offset = 0) {
    Film film(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            film.at(x, y) = Color(0.25f * x + offset, 0.125f * y + offset, 0.5f + offset);
    return film;
}

// Tests write their input images into the working folder with write().
class CompareCli : public testing::CliTest {
protected:
    void write(const Film& film, const std::string& name) {
        write_image(film, (m_work / name).string());
    }

};

TEST_F(CompareCli, IdenticalImagesExitZeroWithInfinitePsnr) {
    write(pattern(4, 3), "a.pfm");
    write(pattern(4, 3), "b.exr");  // another format holding the same floats
    RunResult r = run("compare a.pfm b.exr");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(contains(r.out, "size         4 x 3\n")) << r.out;
    EXPECT_TRUE(contains(r.out, "rmse         0\n")) << r.out;
    EXPECT_TRUE(contains(r.out, "psnr         inf dB\n")) << r.out;
    EXPECT_TRUE(contains(r.out, "differing    0 of 12 pixels\n")) << r.out;
    EXPECT_EQ(r.err, "");
    EXPECT_EQ(listing(), (std::set<std::string>{"a.pfm", "b.exr"}));
}

TEST_F(CompareCli, MaxRmseExceededExitsOneAndNamesTheThreshold) {
    write(pattern(4, 3, 0.125f), "a.pfm");
    write(pattern(4, 3), "b.pfm");
    RunResult over = run("compare a.pfm b.pfm --max-rmse 0.1");
    EXPECT_EQ(over.exit_code, 1) << over.err;
    EXPECT_TRUE(contains(over.out, "rmse         0.125\n")) << over.out;
    EXPECT_TRUE(contains(over.out, "max rmse     0.1 exceeded\n")) << over.out;
    EXPECT_TRUE(contains(over.err, "--max-rmse 0.1")) << over.err;

    RunResult under = run("compare a.pfm b.pfm --max-rmse 0.2");
    EXPECT_EQ(under.exit_code, 0) << under.err;
    EXPECT_TRUE(contains(under.out, "max rmse     0.2 passed\n")) << under.out;

    RunResult none = run("compare a.pfm b.pfm");  // no threshold: differing images still pass
    EXPECT_EQ(none.exit_code, 0) << none.err;
    EXPECT_TRUE(contains(none.out, "differing    12 of 12 pixels\n")) << none.out;
}

TEST_F(CompareCli, SizeMismatchExitsOneNamingBothSizesAndWritesNothing) {
    write(pattern(4, 3), "a.pfm");
    write(pattern(3, 4), "b.png");
    RunResult r = run("compare a.pfm b.png -o diff.png --json d.json");
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_TRUE(contains(r.err, "a.pfm: error:")) << r.err;
    EXPECT_TRUE(contains(r.err, "4 x 3")) << r.err;
    EXPECT_TRUE(contains(r.err, "b.png is 3 x 4")) << r.err;
    EXPECT_EQ(r.out, "");
    EXPECT_EQ(listing(), (std::set<std::string>{"a.pfm", "b.png"}));
}

TEST_F(CompareCli, MissingOrCorruptImageExitsOneNamingItAndWritesNothing) {
    write(pattern(4, 3), "b.pfm");
    RunResult missing = run("compare nowhere.png b.pfm -o diff.png --json d.json");
    EXPECT_EQ(missing.exit_code, 1);
    EXPECT_TRUE(contains(missing.err, "nowhere.png: error:")) << missing.err;

    std::ofstream(m_work / "bad.exr") << "not an exr";
    RunResult corrupt = run("compare b.pfm bad.exr -o diff.exr");
    EXPECT_EQ(corrupt.exit_code, 1);
    EXPECT_TRUE(contains(corrupt.err, "bad.exr: error:")) << corrupt.err;
    EXPECT_EQ(listing(), (std::set<std::string>{"b.pfm", "bad.exr"}));
}

TEST_F(CompareCli, UnwritableOrUnknownDiffIsAUsageError) {
    write(pattern(4, 3), "a.pfm");
    EXPECT_EQ(run("compare a.pfm a.pfm -o diff.gif").exit_code, 2);
    EXPECT_EQ(run("compare a.pfm a.pfm -o no-folder/diff.png").exit_code, 2);
    EXPECT_EQ(run("compare a.pfm a.pfm --json no-folder/d.json").exit_code, 2);
    EXPECT_EQ(run("compare a.pfm").exit_code, 2);
    RunResult overwrite = run("compare a.pfm ./a.pfm -o ./a.pfm");  // would destroy an input
    EXPECT_EQ(overwrite.exit_code, 2);
    EXPECT_TRUE(contains(overwrite.err, "overwrite")) << overwrite.err;
    EXPECT_EQ(listing(), (std::set<std::string>{"a.pfm"}));
}

TEST_F(CompareCli, DiffImagesAndJsonAreWrittenAndReadable) {
    Film a = pattern(4, 3), b = pattern(4, 3);
    a.at(2, 1) = b.at(2, 1) + Color(0, 0.5f, 0.25f);
    write(a, "a.pfm");
    write(b, "b.pfm");
    RunResult r = run("compare a.pfm b.pfm -o diff.png --json d.json");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(contains(r.out, "max error    0.5 at (2, 1)\n")) << r.out;
    Film diff = read_image((m_work / "diff.png").string());
    EXPECT_EQ(diff.width(), 4);
    EXPECT_GT(diff.height(), 3);  // false colour with the legend strip under it
    std::string json = read_file(m_work / "d.json");
    EXPECT_TRUE(contains(json, "\"max_error\": 0.5,")) << json;
    EXPECT_TRUE(contains(json, "\"max_error_x\": 2,")) << json;
    EXPECT_TRUE(contains(json, "\"differing_pixels\": 1,")) << json;

    // Float formats hold the raw error, no legend.
    for (const char* name : {"diff.pfm", "diff.exr"}) {
        ASSERT_EQ(run(std::string("compare a.pfm b.pfm -o ") + name).exit_code, 0) << name;
        Film raw = read_image((m_work / name).string());
        ASSERT_EQ(raw.width(), 4) << name;
        ASSERT_EQ(raw.height(), 3) << name;
        EXPECT_EQ(raw.at(2, 1), Color(0.5f)) << name;
        EXPECT_EQ(raw.at(0, 0), Color(0)) << name;
    }
    EXPECT_EQ(listing(), (std::set<std::string>{"a.pfm", "b.pfm", "d.json", "diff.exr", "diff.pfm",
                                                "diff.png"}));
}

TEST_F(CompareCli, HelpExplainsTheMetrics) {
    RunResult r = run("compare --help");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(contains(r.out, "reference")) << r.out;
    EXPECT_TRUE(contains(r.out, "b^2 + 0.01")) << r.out;
    EXPECT_TRUE(contains(run("--help").out, "compare"));
}

}  // namespace
}  // namespace lucent
