// SPDX-License-Identifier: MIT
// Integration tests of tone reproduction: `render --tonemap`, the scene's `tonemap:` keys,
// `lucent tonemap` developing a linear render again, and bad input that writes nothing.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <set>
#include <string>

#include "cli_fixture.h"
#include "lucent/io/image_io.h"
#include "lucent/render/tonemap.h"
#include "test_helpers.h"

namespace lucent {
namespace {
namespace fs = std::filesystem;
using testing::contains;
using testing::line_of;
using testing::read_file;
using testing::RunResult;
using testing::write_file;

// A small lit YAML scene; tests append a `tonemap:` map (line 8 on).
const std::string kScene =
    "camera: {from: [0, 0, 5], at: [0, 0, 0], resolution: [8, 8]}\n"
    "background: [0.1, 0.2, 0.3]\n"
    "lights:\n"
    "  - {position: [2, 2, 5], color: 6}\n"
    "materials: [{name: m, color: [1, 0.5, 0.25]}]\n"
    "shapes:\n"
    "  - {type: sphere, center: [0, 0, 0], radius: 1, material: m}\n";

class TonemapCli : public testing::CliTest {
protected:
    void SetUp() override {
        testing::CliTest::SetUp();
        write_file(m_work / "scene.nff", testing::kOneSphereNff);
    }
    std::string bytes(const std::string& name) const { return read_file(m_work / name); }
};

TEST_F(TonemapCli, DevelopingTheLinearRenderEqualsRenderingWithTheOperator) {
    for (std::string op :
         {"reinhard", "reinhard-local", "ward", "aces", "khronos-neutral", "clamp"}) {
        ASSERT_EQ(run("render scene.nff -o out.pfm -q").exit_code, 0);
        RunResult direct = run("render scene.nff -o direct.png -q --tonemap " + op);
        ASSERT_EQ(direct.exit_code, 0) << direct.err;
        RunResult dev = run("tonemap out.pfm -o dev.png --tonemap " + op);
        ASSERT_EQ(dev.exit_code, 0) << dev.err;
        EXPECT_EQ(dev.err, "");
        ASSERT_FALSE(bytes("dev.png").empty());
        EXPECT_TRUE(bytes("direct.png") == bytes("dev.png")) << op << ": the images differ";
    }
    // With parameters too, and through an EXR.
    ASSERT_EQ(run("render scene.nff -o out.exr -q").exit_code, 0);
    ASSERT_EQ(
        run("render scene.nff -o direct.ppm -q --tonemap reinhard --key 0.5 --white 3").exit_code,
        0);
    ASSERT_EQ(run("tonemap out.exr -o dev.ppm --tonemap reinhard --key 0.5 --white 3").exit_code,
              0);
    EXPECT_TRUE(bytes("direct.ppm") == bytes("dev.ppm"));
    std::string local = " --tonemap reinhard-local --key 0.3 --phi 4 --epsilon 0.1";
    ASSERT_EQ(run("render scene.nff -o direct.png -q" + local).exit_code, 0);
    ASSERT_EQ(run("tonemap out.exr -o dev.png" + local).exit_code, 0);
    EXPECT_TRUE(bytes("direct.png") == bytes("dev.png"));
}

TEST_F(TonemapCli, DefaultClampKeepsTheOldWritePathsBytes) {
    // The linear PFM holds the film exactly: writing it as the old write_image did must give the
    // bytes that `render` writes now, with and without exposure.
    std::string scene = std::string(LUCENT_SOURCE_DIR) + "/scenes/whitted.yaml";
    ASSERT_EQ(run("render '" + scene + "' -o w.pfm --width 96 -q").exit_code, 0);
    ASSERT_EQ(run("render '" + scene + "' -o w.png --width 96 -q").exit_code, 0);
    ASSERT_EQ(run("render '" + scene + "' -o e.ppm --width 96 -q --exposure 0.7").exit_code, 0);
    Film film = read_image((m_work / "w.pfm").string());
    write_image(film, (m_work / "old.png").string());
    write_image(film, (m_work / "old.ppm").string(), 0.7f);
    ASSERT_FALSE(bytes("w.png").empty());
    EXPECT_TRUE(bytes("w.png") == bytes("old.png"));
    EXPECT_TRUE(bytes("e.ppm") == bytes("old.ppm"));
}

TEST_F(TonemapCli, LinearOutputOfTonemapHoldsTheDisplayLinearValues) {
    Film hdr(3, 2);
    const Color colors[] = {{0.01f, 0.02f, 0.03f}, {0.5f, 0.4f, 0.3f}, {2, 1, 0.5f},
                            {9, 12, 20},           {0, 0, 0},          {150, 120, 90}};
    for (int i = 0; i < 6; ++i) hdr.at(i % 3, i / 3) = colors[i];
    write_image(hdr, (m_work / "in.exr").string());
    for (const char* ext : {".exr", ".pfm"}) {
        std::string out = std::string("dev") + ext;
        RunResult r = run("tonemap in.exr -o " + out + " --tonemap reinhard");
        ASSERT_EQ(r.exit_code, 0) << r.err;
        Film got = read_image((m_work / out).string());
        ToneMapSettings s;
        s.op = "reinhard";
        EXPECT_EQ(got.hash(), tone_map(hdr, s).hash()) << ext;
        EXPECT_GT(got.at(2, 1).r, 1.0f) << "reinhard's colours are not clipped before the display";
    }
}

TEST_F(TonemapCli, SceneTonemapKeysDevelopLikeTheFlags) {
    write_file(m_work / "keys.yaml",
               kScene + "tonemap:\n  operator: reinhard\n  key: 0.4\n  white: 2\n");
    write_file(m_work / "local.yaml", kScene +
                                          "tonemap:\n  operator: reinhard-local\n  phi: 6\n"
                                          "  epsilon: 0.1\n  exposure: 1\n");
    write_file(m_work / "plain.yaml", kScene);
    RunResult keys = run("render keys.yaml -o keys.png");
    ASSERT_EQ(keys.exit_code, 0) << keys.err;
    EXPECT_FALSE(contains(keys.err, "warning")) << keys.err;
    ASSERT_EQ(
        run("render plain.yaml -o flags.png -q --tonemap reinhard --key 0.4 --white 2").exit_code,
        0);
    ASSERT_EQ(run("render plain.yaml -o clamp.png -q").exit_code, 0);
    EXPECT_TRUE(bytes("keys.png") == bytes("flags.png"));
    ASSERT_EQ(run("render local.yaml -o local.png -q").exit_code, 0);
    ASSERT_EQ(run("render plain.yaml -o local-flags.png -q --tonemap reinhard-local --phi 6 "
                  "--epsilon 0.1 --exposure 1")
                  .exit_code,
              0);
    EXPECT_TRUE(bytes("local.png") == bytes("local-flags.png"));
    EXPECT_FALSE(bytes("keys.png") == bytes("clamp.png"));
    // The command line wins over the scene's keys.
    ASSERT_EQ(run("render keys.yaml -o over.png -q --tonemap clamp --key 0.18 --white 1").exit_code,
              0);
    EXPECT_TRUE(bytes("over.png") == bytes("clamp.png"));
}

TEST_F(TonemapCli, AutoExposureMatchesTheExposureOfTheLogAverage) {
    ASSERT_EQ(run("render scene.nff -o out.pfm -q").exit_code, 0);
    Film film = read_image((m_work / "out.pfm").string());
    float exposure = auto_exposure(film, 0.18f);
    ToneMapSettings s;
    s.exposure = exposure;
    write_image(tone_map(film, s), (m_work / "want.png").string());
    ASSERT_EQ(run("render scene.nff -o auto.png -q --auto-exposure").exit_code, 0);
    ASSERT_EQ(run("tonemap out.pfm -o dev.png --auto-exposure").exit_code, 0);
    EXPECT_TRUE(bytes("auto.png") == bytes("want.png"));
    EXPECT_TRUE(bytes("dev.png") == bytes("want.png"));
    RunResult both = run("render scene.nff -o x.png --auto-exposure --exposure 1");
    EXPECT_EQ(both.exit_code, 2);
    EXPECT_FALSE(fs::exists(m_work / "x.png"));
}

TEST_F(TonemapCli, UnknownOperatorIsAUsageErrorListingTheNames) {
    ASSERT_EQ(run("render scene.nff -o out.pfm -q").exit_code, 0);
    for (std::string command : {"render scene.nff -o x.png --tonemap filmic",
                                "tonemap out.pfm -o x.png --tonemap filmic"}) {
        RunResult r = run(command);
        EXPECT_EQ(r.exit_code, 2) << command;
        for (const char* name : kToneOperatorNames)
            EXPECT_TRUE(contains(r.err, name)) << command << ": " << r.err;
        EXPECT_FALSE(fs::exists(m_work / "x.png")) << command;
    }
}

TEST_F(TonemapCli, NonPositiveParametersAreUsageErrors) {
    ASSERT_EQ(run("render scene.nff -o out.pfm -q").exit_code, 0);
    for (std::string option :
         {"--key -0.5", "--key 0", "--white -2", "--display-max -100", "--epsilon 0", "--phi -1"}) {
        for (std::string command : {"render scene.nff -o x.png --tonemap reinhard ",
                                    "tonemap out.pfm -o x.png --tonemap reinhard "}) {
            RunResult r = run(command + option);
            EXPECT_EQ(r.exit_code, 2) << command << option << ": " << r.err;
            EXPECT_TRUE(contains(r.err, option.substr(0, option.find(' ')))) << r.err;
            EXPECT_FALSE(fs::exists(m_work / "x.png")) << command << option;
        }
    }
}

TEST_F(TonemapCli, BadSceneKeysNameTheirLine) {
    struct Case {
        std::string keys, needle, message;
    };
    const Case cases[] = {
        {"tonemap:\n  operator: reinhard\n  key: -0.18\n", "key: -0.18", "key must be > 0"},
        {"tonemap:\n  white: -1\n", "white: -1", "white must be > 0"},
        {"tonemap:\n  display_max: 0\n", "display_max: 0", "display_max must be > 0"},
        {"tonemap:\n  epsilon: -0.05\n", "epsilon: -0.05", "epsilon must be > 0"},
        {"tonemap:\n  operator: filmic\n", "operator: filmic", "known: clamp, reinhard"},
        {"tonemap:\n  exposure: 1\n  auto_exposure: true\n", "auto_exposure", "not both"},
    };
    for (const Case& c : cases) {
        std::string text = kScene + c.keys;
        write_file(m_work / "bad.yaml", text);
        RunResult r = run("render bad.yaml -o x.png");
        EXPECT_EQ(r.exit_code, 1) << c.keys;
        EXPECT_TRUE(contains(r.err, "bad.yaml:" + std::to_string(line_of(text, c.needle)) + ":"))
            << c.keys << r.err;
        EXPECT_TRUE(contains(r.err, c.message)) << r.err;
        EXPECT_FALSE(fs::exists(m_work / "x.png"));
    }
    std::string typo = kScene + "tonemap:\n  operator: aces\n  whitepoint: 2\n";
    write_file(m_work / "typo.yaml", typo);
    RunResult r = run("render typo.yaml -o x.png");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(contains(r.err, "typo.yaml:" + std::to_string(line_of(typo, "whitepoint")) +
                                    ": warning: unknown key 'whitepoint' in tonemap"))
        << r.err;
}

TEST_F(TonemapCli, MissingOrCorruptInputExitsOneAndWritesNothing) {
    write_file(m_work / "corrupt.exr", "v/1\x01 this is not an OpenEXR file");
    write_file(m_work / "corrupt.pfm", "PF\n4 4\n-1.0\nshort");
    for (std::string input : {"missing.exr", "missing.pfm", "corrupt.exr", "corrupt.pfm"}) {
        RunResult r = run("tonemap " + input + " -o dev.png --tonemap reinhard");
        EXPECT_EQ(r.exit_code, 1) << input;
        EXPECT_TRUE(contains(r.err, input + ": error:")) << r.err;
        EXPECT_FALSE(fs::exists(m_work / "dev.png")) << input;
    }
    EXPECT_EQ(listing(), (std::set<std::string>{"corrupt.exr", "corrupt.pfm", "scene.nff"}));
}

TEST_F(TonemapCli, DisplayInputsAndUnwritableOutputsAreUsageErrors) {
    ASSERT_EQ(run("render scene.nff -o out.png -q").exit_code, 0);
    ASSERT_EQ(run("render scene.nff -o out.pfm -q").exit_code, 0);
    RunResult png = run("tonemap out.png -o dev.png");
    EXPECT_EQ(png.exit_code, 2);
    EXPECT_TRUE(contains(png.err, ".exr or .pfm")) << png.err;
    EXPECT_EQ(run("tonemap out.pfm -o no/such/folder/dev.png").exit_code, 2);
    EXPECT_EQ(run("tonemap out.pfm -o dev.tiff").exit_code, 2);
    RunResult self = run("tonemap out.pfm -o out.pfm --tonemap reinhard");
    EXPECT_EQ(self.exit_code, 2);
    EXPECT_TRUE(contains(self.err, "overwrite")) << self.err;
    EXPECT_EQ(listing(), (std::set<std::string>{"out.png", "out.pfm", "scene.nff"}));
}

TEST_F(TonemapCli, RenderWarnsThatLinearOutputsAreNotDeveloped) {
    RunResult r = run("render scene.nff -o out.exr --tonemap aces");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(contains(r.err, "stays scene-linear")) << r.err;
    ASSERT_EQ(run("render scene.nff -o plain.exr -q").exit_code, 0);
    EXPECT_EQ(read_image((m_work / "out.exr").string()).hash(),
              read_image((m_work / "plain.exr").string()).hash());
}

}  // namespace
}  // namespace lucent

namespace lucent {
namespace {

class JpegCli : public testing::CliTest {};

// Mean absolute difference of two images of the same size, over channels.
double mean_difference(const Film& a, const Film& b) {
    double sum = 0;
    for (size_t i = 0; i < a.pixels().size(); ++i) {
        const Color &p = a.pixels()[i], &q = b.pixels()[i];
        sum += std::fabs(p.r - q.r) + std::fabs(p.g - q.g) + std::fabs(p.b - q.b);
    }
    return sum / (3.0 * a.pixels().size());
}

TEST_F(JpegCli, JpegIsTheDevelopedImageWithinItsQuality) {
    write_file(m_work / "scene.yaml", std::string(R"(camera: {from: [0, 0, 5], at: [0, 0, 0], resolution: [64, 48]}
background: [0.2, 0.3, 0.5]
lights:
  - {position: [2, 2, 5], color: 1}
materials: [{name: m, color: [1, 0.5, 0.25]}]
shapes:
  - {type: sphere, center: [0, 0, 0], radius: 1.5, material: m}
)"));
    ASSERT_EQ(run("render scene.yaml -o ref.png -q --tonemap aces").exit_code, 0);
    RunResult r = run("render scene.yaml -o out.jpg -q --tonemap aces --jpeg-quality 95");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    std::string bytes = testing::read_file(m_work / "out.jpg");
    ASSERT_GT(bytes.size(), 2u);
    EXPECT_EQ(uint8_t(bytes[0]), 0xFF);  // a JPEG's start-of-image marker
    EXPECT_EQ(uint8_t(bytes[1]), 0xD8);
    Film png = read_image((m_work / "ref.png").string());
    Film jpg = read_image((m_work / "out.jpg").string());
    ASSERT_EQ(jpg.width(), 64);
    ASSERT_EQ(jpg.height(), 48);
    EXPECT_LT(mean_difference(png, jpg), 0.01);
    // Lower quality, smaller file; `lucent tonemap` writes JPEG too.
    ASSERT_EQ(run("render scene.yaml -o low.jpg -q --tonemap aces --jpeg-quality 10").exit_code, 0);
    EXPECT_LT(testing::read_file(m_work / "low.jpg").size(), bytes.size());
    ASSERT_EQ(run("render scene.yaml -o lin.pfm -q").exit_code, 0);
    ASSERT_EQ(run("tonemap lin.pfm -o dev.jpg --tonemap aces --jpeg-quality 95").exit_code, 0);
    EXPECT_TRUE(testing::read_file(m_work / "dev.jpg") == bytes);
    r = run("render scene.yaml -o bad.jpg --jpeg-quality 0");
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_FALSE(fs::exists(m_work / "bad.jpg"));
}

}  // namespace
}  // namespace lucent
