// SPDX-License-Identifier: MIT
// Integration tests of virtual photography on the command line: environment maps and skies in
// scenes, the physical camera's keys, 16-bit PNG with its colour-space chunks, NFF colours read
// as display values, and bad input that names its line and writes nothing.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <set>
#include <string>

#include "cli_fixture.h"
#include "lucent/io/image_io.h"
#include "test_helpers.h"

namespace lucent {
namespace {
using testing::contains;
using testing::read_file;
using testing::RunResult;
using testing::write_file;

const std::string kCamera =
    "camera: {from: [0, 1, 4], at: [0, 0.5, 0], resolution: [16, 12]}\n";
const std::string kBody =
    "render: {integrator: path, spp: 2}\n"
    "materials: [{name: m, type: diffuse, color: 0.5}]\n"
    "shapes: [{type: sphere, center: [0, 0.5, 0], radius: 0.5, material: m}]\n";

class PhotographyCli : public testing::CliTest {
protected:
    void SetUp() override {
        testing::CliTest::SetUp();
        Film map(32, 16);
        for (int y = 0; y < 16; ++y)
            for (int x = 0; x < 32; ++x) map.at(x, y) = Color(y < 8 ? 2.0f : 0.2f);
        write_image(map, (m_work / "sky.exr").string());
        Film wide(48, 16);
        write_image(wide, (m_work / "wide.exr").string());
        write_file(m_work / "broken.exr", "this is not an EXR file");
    }
    RunResult render(const std::string& scene_text, const std::string& flags = "") {
        write_file(m_work / "scene.yaml", scene_text);
        return run("render scene.yaml -o out.png " + flags);
    }
    bool wrote_output() const { return listing().count("out.png") > 0; }
};

TEST_F(PhotographyCli, EnvironmentMapLightsTheScene) {
    RunResult r = render(kCamera + "environment: {file: sky.exr, rotation: 30, intensity: 0.5}\n" +
                         kBody);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    Film image = read_image((m_work / "out.png").string());
    EXPECT_GT(luminance(image.at(8, 6)), 0.05f);  // the sphere, lit from above
}

TEST_F(PhotographyCli, MissingOrCorruptMapNamesTheLineAndWritesNothing) {
    for (const char* file : {"nowhere.exr", "broken.exr"}) {
        RunResult r = render(kCamera + "environment: {file: " + file + "}\n" + kBody);
        EXPECT_EQ(r.exit_code, 1) << file;
        EXPECT_TRUE(contains(r.err, "scene.yaml:2:")) << r.err;
        EXPECT_TRUE(contains(r.err, "cannot read environment map")) << r.err;
        EXPECT_FALSE(wrote_output());
    }
}

TEST_F(PhotographyCli, MapThatIsNotTwoToOneIsAWarning) {
    RunResult r = render(kCamera + "environment: {file: wide.exr}\n" + kBody);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(contains(r.err, "scene.yaml:2: warning: environment map")) << r.err;
    EXPECT_TRUE(contains(r.err, "48 x 16, not 2:1")) << r.err;
}

TEST_F(PhotographyCli, SunBelowTheHorizonIsAWarningAndADarkSky) {
    RunResult r = render(kCamera + "sky: {sun_elevation: -10}\n" + kBody);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(contains(r.err, "night sky is dark")) << r.err;
    Film image = read_image((m_work / "out.png").string());
    for (const Color& c : image.pixels()) EXPECT_TRUE(c.is_black());
}

TEST_F(PhotographyCli, SkyWithPhysicalCameraIsExposedLikeADaylightPhotograph) {
    // Sunny 16: ISO 100, 1/125 s at f/16 puts a sunlit grey mid-scale.
    RunResult r = render("camera: {from: [0, 1, 4], at: [0, 0.5, 0], resolution: [16, 12], "
                         "iso: 100, shutter: 0.008, f_number: 16}\n"
                         "sky: {sun_elevation: 45, sun_azimuth: 30, turbidity: 3}\n" + kBody);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    Film image = read_image((m_work / "out.png").string());
    float lit = luminance(image.at(8, 5));
    EXPECT_GT(lit, 0.05f);
    EXPECT_LT(lit, 0.95f);
}

TEST_F(PhotographyCli, InfoShowsTheExposureTheSkyAndTheToneOperator) {
    write_file(m_work / "scene.yaml",
               "camera: {from: [0, 1, 4], at: [0, 0.5, 0], iso: 100, shutter: 0.008, f_number: 16}\n"
               "sky: {sun_elevation: 30, turbidity: 4}\ntonemap: {operator: aces}\n" + kBody);
    RunResult r = run("info scene.yaml");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    // EV100 = log2(16^2 / 0.008 * 100 / 100) = 14.97.
    EXPECT_TRUE(contains(r.out, "ISO 100, 0.008 s at f/16: EV100 14.97")) << r.out;
    EXPECT_TRUE(contains(r.out, "Preetham sky, turbidity 4, sun 30.0 degrees up")) << r.out;
    EXPECT_TRUE(contains(r.out, "tonemap    aces")) << r.out;
}

TEST_F(PhotographyCli, BadPhotographicKeysNameTheirLine) {
    const struct {
        std::string camera_keys, message;
    } cases[] = {
        {"iso: -100", "iso must be > 0"},
        {"shutter: 0", "shutter time must be > 0"},
        {"f_number: -2", "f_number must be > 0"},
        {"fov: 40, focal_length: 50", "give fov or focal_length, not both"},
        {"sensor: 36", "sensor needs a focal_length"},
    };
    for (const auto& c : cases) {
        RunResult r = render("\ncamera: {from: [0, 1, 4], at: [0, 0.5, 0], " + c.camera_keys +
                             "}\n" + kBody);
        EXPECT_EQ(r.exit_code, 1) << c.camera_keys;
        EXPECT_TRUE(contains(r.err, "scene.yaml:2:")) << r.err;
        EXPECT_TRUE(contains(r.err, c.message)) << c.camera_keys << ": " << r.err;
        EXPECT_FALSE(wrote_output());
    }
    RunResult both = render(kCamera + "background: 1\nsky: {}\n" + kBody);
    EXPECT_EQ(both.exit_code, 1);
    EXPECT_TRUE(contains(both.err, "scene.yaml:2:")) << both.err;
    RunResult turbid = render(kCamera + "sky: {turbidity: 0.5}\n" + kBody);
    EXPECT_EQ(turbid.exit_code, 1);
    EXPECT_TRUE(contains(turbid.err, "scene.yaml:2:")) << turbid.err;
}

// The PNG's chunks in order: (type, data).
std::vector<std::pair<std::string, std::string>> png_chunks(const std::string& bytes) {
    std::vector<std::pair<std::string, std::string>> chunks;
    for (size_t at = 8; at + 12 <= bytes.size();) {
        auto u8 = [&](size_t i) { return uint32_t(static_cast<unsigned char>(bytes[i])); };
        uint32_t size = u8(at) << 24 | u8(at + 1) << 16 | u8(at + 2) << 8 | u8(at + 3);
        chunks.emplace_back(bytes.substr(at + 4, 4), bytes.substr(at + 8, size));
        at += 12 + size;
    }
    return chunks;
}

TEST_F(PhotographyCli, SixteenBitPngSaysItIsSrgb) {
    write_file(m_work / "scene.nff", testing::kOneSphereNff);
    ASSERT_EQ(run("render scene.nff -o deep.png --bit-depth 16 -q").exit_code, 0);
    ASSERT_EQ(run("render scene.nff -o shallow.png -q").exit_code, 0);
    ASSERT_EQ(run("render scene.nff -o linear.pfm -q").exit_code, 0);
    auto chunks = png_chunks(read_file(m_work / "deep.png"));
    ASSERT_GE(chunks.size(), 5u);
    EXPECT_EQ(chunks[0].first, "IHDR");
    EXPECT_EQ(int(static_cast<unsigned char>(chunks[0].second[8])), 16);
    std::set<std::string> types;
    for (const auto& c : chunks) types.insert(c.first);
    EXPECT_TRUE(types.count("sRGB") && types.count("gAMA") && types.count("cHRM"));
    EXPECT_EQ(png_chunks(read_file(m_work / "shallow.png"))[0].second[8], 8);
    // The 16-bit codes are the sRGB curve of the linear render, to half a code.
    Film linear = read_image((m_work / "linear.pfm").string());
    std::string deep = read_file(m_work / "deep.png");
    ASSERT_EQ(run("render scene.nff -o deep.ppm --bit-depth 16 -q").exit_code, 0);
    std::string ppm = read_file(m_work / "deep.ppm");
    std::string header = "P6\n" + std::to_string(linear.width()) + " " +
                         std::to_string(linear.height()) + "\n65535\n";
    ASSERT_EQ(ppm.substr(0, header.size()), header);
    ASSERT_EQ(linear.pixels().size(), 64u);
    for (int i : {0, 7, 27, 63}) {
        size_t at = header.size() + 6 * size_t(i);
        int code = static_cast<unsigned char>(ppm[at]) << 8 | static_cast<unsigned char>(ppm[at + 1]);
        EXPECT_NEAR(code, linear_to_srgb(linear.pixels()[i].r) * 65535, 0.5 + 1e-3) << i;
    }
}

TEST_F(PhotographyCli, NffColoursComeOutAsTheFileWroteThem) {
    // SPD's published pictures show `b 0.078 0.361 0.753` as (20, 92, 192).
    write_file(m_work / "sky.nff",
               "b 0.078 0.361 0.753\nv\nfrom 0 0 5\nat 0 0 0\nup 0 1 0\nangle 30\nhither 1\n"
               "resolution 4 4\nl 0 5 5\nf 1 1 1 1 0 1 0 1\ns 0 0 -100 0.001\n");
    ASSERT_EQ(run("render sky.nff -o srgb.ppm -q").exit_code, 0);
    ASSERT_EQ(run("render sky.nff -o linear.ppm -q --nff-colors linear").exit_code, 0);
    auto pixel = [&](const std::string& name) {
        std::string ppm = read_file(m_work / name);
        std::string rgb = ppm.substr(ppm.size() - 3);
        return std::vector<int>{static_cast<unsigned char>(rgb[0]), static_cast<unsigned char>(rgb[1]),
                                static_cast<unsigned char>(rgb[2])};
    };
    EXPECT_EQ(pixel("srgb.ppm"), (std::vector<int>{20, 92, 192}));
    EXPECT_EQ(pixel("linear.ppm"), (std::vector<int>{79, 162, 225}));  // the old reading
    RunResult bad = run("render sky.nff -o x.ppm --nff-colors gamma");
    EXPECT_EQ(bad.exit_code, 2);
}

}  // namespace
}  // namespace lucent
