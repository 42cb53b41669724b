// SPDX-License-Identifier: MIT
// EXR files: exact float round trips, layer channel names, the grey fallback, and errors that
// name the file for missing, foreign and truncated files.
#include "lucent/io/exr_io.h"

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfStandardAttributes.h>
#include <OpenEXR/ImfStringAttribute.h>
#include <OpenEXR/ImfTiledOutputFile.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <set>

#include "lucent/core/error.h"
#include "lucent/io/image_io.h"
#include "test_helpers.h"

namespace lucent {
namespace {
namespace fs = std::filesystem;
using testing::contains;
using testing::error_from;

fs::path fresh_dir(const std::string& name) {
    fs::path dir = fs::temp_directory_path() / ("lucent-exr-test-" + name);
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

std::string file_bytes(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

bool same_bits(float a, float b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Values a half channel would round or lose: negatives, beyond 65504, tiny, irrational.
const float kAwkward[] = {-3.25f,  1e20f,       -1e-30f,
                          0.1f,    65505.0f,    123456.789f,
                          0.0f,    -0.0f,       std::numeric_limits<float>::denorm_min(),
                          3.4e38f, 1.0f / 3.0f, -7e5f};

TEST(ExrIo, FloatChannelsRoundTripBitForBit) {
    fs::path dir = fresh_dir("round-trip");
    const int w = 5, h = 3;  // not square, so a transposed or flipped read shows
    ExrLayer rgb{"", 3, {}};
    for (int i = 0; i < w * h * 3; ++i)
        rgb.pixels.push_back(kAwkward[i % std::size(kAwkward)] * (i % 2 ? 1 : -1) + i);
    rgb.pixels[0] = -1e20f;
    rgb.pixels[4] = 6e37f;
    std::string path = (dir / "image.exr").string();
    write_exr(path, w, h, {rgb});
    Film film = read_exr(path);
    ASSERT_EQ(film.width(), w);
    ASSERT_EQ(film.height(), h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const float* expected = rgb.pixels.data() + (size_t(y) * w + x) * 3;
            const Color& c = film.at(x, y);
            EXPECT_TRUE(same_bits(c.r, expected[0])) << x << "," << y << ": " << c.r;
            EXPECT_TRUE(same_bits(c.g, expected[1])) << x << "," << y << ": " << c.g;
            EXPECT_TRUE(same_bits(c.b, expected[2])) << x << "," << y << ": " << c.b;
        }
}

TEST(ExrIo, ImageIoWritesAndReadsExrByExtension) {
    fs::path dir = fresh_dir("image-io");
    Film film(4, 2);
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 4; ++x)
            film.at(x, y) = Color(kAwkward[x + 4 * y], -float(x), 1e6f * float(y + 1));
    EXPECT_EQ(image_format_for("a/B.EXR"), ImageFormat::Exr);
    EXPECT_NO_THROW(check_writable((dir / "out.exr").string()));
    std::string path = (dir / "out.exr").string();
    write_image(film, path, 1.0f);  // exposure 1 doubles every value, exactly
    Film back = read_image(path);
    ASSERT_EQ(back.width(), 4);
    ASSERT_EQ(back.height(), 2);
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 4; ++x) {
            EXPECT_TRUE(same_bits(back.at(x, y).r, 2 * film.at(x, y).r)) << x << "," << y;
            EXPECT_TRUE(same_bits(back.at(x, y).g, 2 * film.at(x, y).g)) << x << "," << y;
            EXPECT_TRUE(same_bits(back.at(x, y).b, 2 * film.at(x, y).b)) << x << "," << y;
        }
    // Written by rename: only the image is left in the folder.
    std::set<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir))
        names.insert(entry.path().filename().string());
    EXPECT_EQ(names, std::set<std::string>{"out.exr"});
}

TEST(ExrIo, LayersGetDottedChannelNamesAsFloatWithZip) {
    fs::path dir = fresh_dir("layers");
    const int w = 3, h = 2;
    ExrLayer beauty{"", 3, std::vector<float>(w * h * 3, 0.5f)};
    ExrLayer normal{"normal", 3, {}};
    for (int i = 0; i < w * h; ++i)
        normal.pixels.insert(normal.pixels.end(), {0.0f, -1.0f, float(i)});
    ExrLayer depth{"depth", 1, {}};
    for (int i = 0; i < w * h; ++i) depth.pixels.push_back(10.0f * i);  // row 0 holds 0, 10, 20
    std::string path = (dir / "layers.exr").string();
    write_exr(path, w, h, {beauty, normal, depth});

    Imf::InputFile file(path.c_str());
    EXPECT_EQ(file.header().compression(), Imf::ZIP_COMPRESSION);
    std::set<std::string> names;
    for (auto it = file.header().channels().begin(); it != file.header().channels().end(); ++it) {
        names.insert(it.name());
        EXPECT_EQ(it.channel().type, Imf::FLOAT) << it.name();
    }
    EXPECT_EQ(names, (std::set<std::string>{"R", "G", "B", "normal.R", "normal.G", "normal.B",
                                            "depth.Y"}));
    std::set<std::string> layers;
    file.header().channels().layers(layers);
    EXPECT_EQ(layers, (std::set<std::string>{"depth", "normal"}));

    // The file's first scanline (y = data window's min) is row 0 of the layer.
    std::vector<float> read_depth(w * h), read_normal_b(w * h);
    Imf::FrameBuffer frame;
    const Imath::Box2i window = file.header().dataWindow();
    frame.insert("depth.Y", Imf::Slice::Make(Imf::FLOAT, read_depth.data(), window));
    frame.insert("normal.B", Imf::Slice::Make(Imf::FLOAT, read_normal_b.data(), window));
    file.setFrameBuffer(frame);
    file.readPixels(window.min.y, window.max.y);
    EXPECT_EQ(read_depth, depth.pixels);
    for (int i = 0; i < w * h; ++i) EXPECT_EQ(read_normal_b[i], float(i));

    // The default image is the unnamed layer, not the others.
    Film film = read_exr(path);
    for (const Color& c : film.pixels()) EXPECT_EQ(c, Color(0.5f));
}

TEST(ExrIo, GreyLayerIsReadAsEqualChannels) {
    fs::path dir = fresh_dir("grey");
    std::string path = (dir / "grey.exr").string();
    write_exr(path, 2, 1, {ExrLayer{"", 1, {-2.5f, 1e9f}}});
    Imf::InputFile file(path.c_str());
    EXPECT_NE(file.header().channels().findChannel("Y"), nullptr);
    Film film = read_exr(path);
    EXPECT_EQ(film.at(0, 0), Color(-2.5f));
    EXPECT_EQ(film.at(1, 0), Color(1e9f));
}

TEST(ExrIo, FileWithoutRgbOrYIsAnErrorNamingIt) {
    fs::path dir = fresh_dir("no-rgb");
    std::string path = (dir / "depth-only.exr").string();
    write_exr(path, 2, 2, {ExrLayer{"depth", 1, {1, 2, 3, 4}}});
    Error e = error_from([&] { read_exr(path); }, path);
    EXPECT_EQ(e.loc().file, path);
    EXPECT_TRUE(contains(e.message(), "neither R, G, B nor Y")) << e.what();
    EXPECT_TRUE(contains(e.message(), "depth.Y")) << e.what();
}

TEST(ExrIo, MissingForeignAndTruncatedFilesAreErrorsNamingThem) {
    fs::path dir = fresh_dir("corrupt");
    std::string missing = (dir / "nowhere.exr").string();
    EXPECT_EQ(error_from([&] { read_exr(missing); }, missing).loc().file, missing);
    EXPECT_EQ(error_from([&] { read_image(missing); }, missing).loc().file, missing);

    std::string foreign = (dir / "text.exr").string();
    std::ofstream(foreign) << "this is not an OpenEXR file, only text that claims to be one\n";
    Error e = error_from([&] { read_image(foreign); }, foreign);
    EXPECT_EQ(e.loc().file, foreign);
    EXPECT_TRUE(contains(e.what(), foreign)) << e.what();

    // A larger image so the pixel data spans several ZIP blocks of 16 scanlines.
    const int w = 40, h = 50;
    ExrLayer rgb{"", 3, {}};
    for (int i = 0; i < w * h * 3; ++i) rgb.pixels.push_back(std::sin(0.37f * i) * 100.0f);
    std::string good = (dir / "good.exr").string();
    write_exr(good, w, h, {rgb});
    std::string bytes = file_bytes(good);
    ASSERT_GT(bytes.size(), 400u);
    for (size_t keep : {size_t(0), size_t(3), size_t(40), bytes.size() / 3, bytes.size() / 2,
                        bytes.size() - 100, bytes.size() - 1}) {
        std::string cut = (dir / "cut.exr").string();
        std::ofstream(cut, std::ios::binary) << bytes.substr(0, keep);
        Error cut_error =
            error_from([&] { read_image(cut); }, "first " + std::to_string(keep) + " bytes");
        EXPECT_EQ(cut_error.loc().file, cut) << keep;
        EXPECT_TRUE(contains(cut_error.what(), "cut.exr")) << cut_error.what();
    }
}

// Lucent reads EXR through OpenEXR's C library (Core), and B44 and DWA files through the C++
// library's RGBA interface; the tests check both against the C++ library's own reading (an implementation
// apart from Core in OpenEXR 3.1) of files that the C++ library writes.

// Writes channels (names, all of one type) of a w x h image whose data window starts at
// (x0, y0), scanline or in tiles of 16 x 8, with the C++ library; values[c] is channel c.
void write_with_imf(const std::string& path, const std::vector<std::string>& names,
                    Imf::PixelType type, Imf::Compression compression, bool tiled, int x0, int y0,
                    int w, int h, const std::vector<std::vector<float>>& values) {
    Imath::Box2i window(Imath::V2i(x0, y0), Imath::V2i(x0 + w - 1, y0 + h - 1));
    Imf::Header header(window, window);
    header.compression() = compression;
    if (tiled) header.setTileDescription(Imf::TileDescription(16, 8, Imf::ONE_LEVEL));
    std::vector<std::vector<half>> halves(names.size());
    Imf::FrameBuffer frame;
    for (size_t c = 0; c < names.size(); ++c) {
        header.channels().insert(names[c], Imf::Channel(type));
        char* base;
        size_t size = type == Imf::HALF ? sizeof(half) : sizeof(float);
        if (type == Imf::HALF) {
            halves[c].assign(values[c].begin(), values[c].end());
            base = reinterpret_cast<char*>(halves[c].data());
        } else {
            base = reinterpret_cast<char*>(const_cast<float*>(values[c].data()));
        }
        base -= (x0 + int64_t(y0) * w) * int64_t(size);  // the slice's origin is pixel (0, 0)
        frame.insert(names[c], Imf::Slice(type, base, size, size * w));
    }
    if (tiled) {
        Imf::TiledOutputFile file(path.c_str(), header);
        file.setFrameBuffer(frame);
        file.writeTiles(0, file.numXTiles() - 1, 0, file.numYTiles() - 1);
    } else {
        Imf::OutputFile file(path.c_str(), header);
        file.setFrameBuffer(frame);
        file.writePixels(h);
    }
}

// A channel as the C++ library reads it, as floats, row 0 at the data window's top.
std::vector<float> read_with_imf(const std::string& path, const std::string& name) {
    Imf::InputFile file(path.c_str());
    const Imath::Box2i window = file.header().dataWindow();
    const int w = window.max.x - window.min.x + 1, h = window.max.y - window.min.y + 1;
    std::vector<float> values(size_t(w) * h);
    Imf::FrameBuffer frame;
    frame.insert(name, Imf::Slice::Make(Imf::FLOAT, values.data(), window));
    file.setFrameBuffer(frame);
    file.readPixels(window.min.y, window.max.y);
    return values;
}

TEST(ExrIo, ReadsWhatOpenExrWritesInEveryCompressionAsOpenExrReadsIt) {
    fs::path dir = fresh_dir("compressions");
    const int w = 37, h = 21;  // not a multiple of any chunk's lines or of the tiles
    std::vector<std::vector<float>> rgb(3);
    for (int c = 0; c < 3; ++c)
        for (int i = 0; i < w * h; ++i)
            rgb[c].push_back(kAwkward[(i + c) % std::size(kAwkward)] * 1e-3f +
                             std::sin(0.11f * i + c) * 50.0f);
    int files = 0;
    for (int compression = Imf::NO_COMPRESSION; compression < Imf::NUM_COMPRESSION_METHODS;
         ++compression)
        for (Imf::PixelType type : {Imf::HALF, Imf::FLOAT})
            for (bool tiled : {false, true})
                for (bool grey : {false, true}) {
                    const bool half_rgba = compression == Imf::B44_COMPRESSION ||
                                           compression == Imf::B44A_COMPRESSION ||
                                           compression == Imf::DWAA_COMPRESSION ||
                                           compression == Imf::DWAB_COMPRESSION;
                    std::string what = "compression " + std::to_string(compression) +
                                       (type == Imf::HALF ? " half" : " float") +
                                       (tiled ? " tiled" : " scanline") + (grey ? " Y" : " RGB");
                    std::string path = (dir / ("image-" + std::to_string(files++) + ".exr")).string();
                    std::vector<std::string> names =
                        grey ? std::vector<std::string>{"Y"} : std::vector<std::string>{"B", "G", "R"};
                    std::vector<std::vector<float>> values =
                        grey ? std::vector<std::vector<float>>{rgb[0]}
                             : std::vector<std::vector<float>>{rgb[2], rgb[1], rgb[0]};
                    write_with_imf(path, names, type, Imf::Compression(compression), tiled, 3,
                                   -2, w, h, values);
                    Film film = read_exr(path);
                    ASSERT_EQ(film.width(), w) << what;
                    ASSERT_EQ(film.height(), h) << what;
                    std::vector<float> expected[3];
                    for (int c = 0; c < 3; ++c) {
                        expected[c] = read_with_imf(path, grey ? "Y" : std::string(1, "RGB"[c]));
                        // Through the RGBA interface (B44, DWA) 32-bit values come as half.
                        if (half_rgba && type == Imf::FLOAT)
                            for (float& v : expected[c]) v = float(half(v));
                    }
                    int wrong = 0;
                    for (int y = 0; y < h; ++y)
                        for (int x = 0; x < w; ++x) {
                            const Color& got = film.at(x, y);
                            const size_t i = size_t(y) * w + x;
                            wrong += !same_bits(got.r, expected[0][i]) ||
                                     !same_bits(got.g, expected[1][i]) ||
                                     !same_bits(got.b, expected[2][i]);
                        }
                    EXPECT_EQ(wrong, 0) << what;
                }
}

TEST(ExrIo, OpenExrReadsTheAttributesAndUintChannelsWritten) {
    fs::path dir = fresh_dir("attributes");
    const int w = 3, h = 20;  // more lines than one ZIP chunk's 16
    std::vector<uint32_t> expected;
    for (int i = 0; i < w * h; ++i) expected.push_back(0xFFFFFFF0u + uint32_t(i) * 977u);
    ExrUintChannel counts{"lucent.count", ExrUints(expected.begin(), expected.end())};
    ExrLayer grey{"", 1, std::vector<float>(w * h, 0.25f)};
    std::string path = (dir / "data.exr").string();
    write_exr(path, w, h, {grey}, {counts},
              {{"lucent.scene", "cornell.yaml"}, {"lucent.note", std::string("a\0b", 3)}});

    Imf::InputFile file(path.c_str());
    EXPECT_EQ(file.header().compression(), Imf::ZIP_COMPRESSION);
    EXPECT_TRUE(Imf::hasChromaticities(file.header()));
    const auto* scene = file.header().findTypedAttribute<Imf::StringAttribute>("lucent.scene");
    ASSERT_NE(scene, nullptr);
    EXPECT_EQ(scene->value(), "cornell.yaml");
    const Imf::Channel* channel = file.header().channels().findChannel("lucent.count");
    ASSERT_NE(channel, nullptr);
    EXPECT_EQ(channel->type, Imf::UINT);
    std::vector<uint32_t> values(size_t(w) * h);
    Imf::FrameBuffer frame;
    const Imath::Box2i window = file.header().dataWindow();
    frame.insert("lucent.count", Imf::Slice::Make(Imf::UINT, values.data(), window));
    file.setFrameBuffer(frame);
    file.readPixels(window.min.y, window.max.y);
    EXPECT_EQ(values, expected);
    EXPECT_EQ(read_with_imf(path, "Y"), grey.pixels);

    ExrData data = read_exr_data(path, {"lucent.count"});
    const ExrUints& back = data.uints["lucent.count"];
    EXPECT_EQ(std::vector<uint32_t>(back.begin(), back.end()), expected);
    EXPECT_EQ(data.attributes["lucent.scene"], "cornell.yaml");
    EXPECT_EQ(data.width, w);
    EXPECT_EQ(data.height, h);
}

// A few bytes that claim a huge image: the data window of a small file (one chunk of 16
// scanlines) widened in place, so that its chunk decodes to the wrong size. It is refused with
// an error, without the pixels it claims being allocated and written first. (Found by exr_fuzz;
// through OpenEXR's C++ library, the widest of these took 8.5 s and 2.3 GB, and gave an image.)
TEST(ExrIo, SmallFileClaimingAHugeImageIsRefused) {
    fs::path dir = fresh_dir("huge");
    std::string path = (dir / "small.exr").string();
    write_exr(path, 8, 16, {ExrLayer{"", 1, std::vector<float>(8 * 16, 0.5f)}});
    const std::string bytes = file_bytes(path);
    const std::string key("dataWindow\0box2i\0", 17);
    const size_t at = bytes.find(key);
    ASSERT_NE(at, std::string::npos);
    for (int32_t x_max : {(1 << 22) - 1, (1 << 24) - 1, (1 << 25) - 1}) {  // up to 2^29 pixels
        std::string patched = bytes;
        std::memcpy(&patched[at + key.size() + 4 + 8], &x_max, sizeof x_max);  // size, min, max.x
        std::string huge = (dir / "huge.exr").string();
        std::ofstream(huge, std::ios::binary) << patched;
        Error e = error_from([&] { read_exr(huge); }, "x max " + std::to_string(x_max));
        EXPECT_EQ(e.loc().file, huge) << e.what();
    }
}

// OpenEXR 3.1's C++ library (the B44 and DWA path) allocates what an attribute claims before
// reading it: a claim beyond the file is refused before that library sees the file.
TEST(ExrIo, AttributeClaimingMoreThanTheFileIsRefusedBeforeTheCxxLibrary) {
    fs::path dir = fresh_dir("attribute-size");
    std::string path = (dir / "b44.exr").string();
    {
        const int w = 4, h = 4;
        std::vector<half> grey(w * h, half(0.5f));
        Imf::Header header(w, h);
        header.compression() = Imf::B44_COMPRESSION;
        header.insert("note", Imf::StringAttribute("abcd"));
        header.channels().insert("Y", Imf::Channel(Imf::HALF));
        Imf::FrameBuffer frame;
        frame.insert("Y", Imf::Slice(Imf::HALF, reinterpret_cast<char*>(grey.data()),
                                     sizeof(half), sizeof(half) * w));
        Imf::OutputFile file(path.c_str(), header);
        file.setFrameBuffer(frame);
        file.writePixels(h);
    }
    EXPECT_EQ(read_exr(path).at(0, 0), Color(0.5f));
    std::string bytes = file_bytes(path);
    const std::string key("note\0string\0", 12);
    const size_t at = bytes.find(key);
    ASSERT_NE(at, std::string::npos);
    const int32_t claim = 0x73000004;  // 1.9 GB
    std::memcpy(&bytes[at + key.size()], &claim, sizeof claim);
    std::ofstream(path, std::ios::binary) << bytes;
    Error e = error_from([&] { read_exr(path); }, path);
    EXPECT_EQ(e.loc().file, path);
    EXPECT_TRUE(contains(e.message(), "attribute 'note' claims more bytes than the file holds"))
        << e.what();
}

TEST(ExrIo, BadLayersAreRefusedAndNothingIsWritten) {
    fs::path dir = fresh_dir("bad-layers");
    std::string path = (dir / "bad.exr").string();
    EXPECT_THROW(write_exr(path, 2, 2, {ExrLayer{"", 3, std::vector<float>(11)}}), Error);
    EXPECT_THROW(write_exr(path, 2, 2, {ExrLayer{"", 2, std::vector<float>(8)}}), Error);
    EXPECT_THROW(write_exr(path, 1, 1, {ExrLayer{"a", 1, {1}}, ExrLayer{"a", 1, {2}}}), Error);
    EXPECT_THROW(write_exr(path, 0, 1, {ExrLayer{"", 1, {}}}), Error);
    EXPECT_THROW(write_exr((dir / "no-folder" / "x.exr").string(), 1, 1, {ExrLayer{"", 1, {1}}}),
                 Error);
    EXPECT_TRUE(fs::is_empty(dir));
}

}  // namespace
}  // namespace lucent
