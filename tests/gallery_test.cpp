// SPDX-License-Identifier: MIT
// Every example scene under scenes/ loads, builds and renders an image with something in it.
#include <gtest/gtest.h>

#include <filesystem>

#include "lucent/io/yaml_reader.h"
#include "test_scenes.h"

namespace lucent {
namespace {
namespace fs = std::filesystem;

class Gallery : public ::testing::TestWithParam<std::string> {};

TEST_P(Gallery, SceneRendersAnImageWithSomethingInIt) {
    std::string path = std::string(LUCENT_SOURCE_DIR) + "/scenes/" + GetParam();
    std::vector<std::string> warnings;
    SceneDesc d = read_yaml_scene(path, &warnings);
    EXPECT_TRUE(warnings.empty()) << warnings.front();
    d.camera.height = std::max(1, d.camera.height * 96 / d.camera.width);
    d.camera.width = 96;
    if (d.settings.integrator == "sppm") {  // a few iterations of few photons: seconds, not minutes
        d.settings.spp = 2;
        d.settings.photons = 20000;
    }
    Film film = testing::render(d, 2);
    int not_background = 0;
    float lo = 1e30f, hi = -1e30f;
    for (const Color& c : film.pixels()) {
        not_background += !(c == d.background);
        lo = std::min(lo, c.g);
        hi = std::max(hi, c.g);
    }
    EXPECT_GT(not_background, int(film.pixels().size()) / 4) << "the objects fill the view";
    EXPECT_GT(hi - lo, 0.1f) << "the image has contrast";
}

INSTANTIATE_TEST_SUITE_P(Scenes, Gallery,
                         ::testing::Values("whitted.yaml", "gallery/bunnies.yaml",
                                           "gallery/spot.yaml", "gallery/textures.yaml",
                                           "gallery/cornell.yaml", "gallery/distribution.yaml",
                                           "gallery/materials.yaml", "gallery/environment.yaml",
                                           "gallery/outdoor/noon.yaml",
                                           "gallery/outdoor/afternoon.yaml",
                                           "gallery/outdoor/sunset.yaml", "gallery/caustic.yaml"),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                             std::string name = fs::path(info.param).stem().string();
                             for (char& c : name)
                                 if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                             return name;
                         });

}  // namespace
}  // namespace lucent
