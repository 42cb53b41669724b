// SPDX-License-Identifier: MIT
// Image decoding through stb_image, bilinear lookup with wrap modes, checkers and Perlin noise.
#include "lucent/scene/texture.h"

#include <stb/stb_image.h>

#include <array>
#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "lucent/core/error.h"
#include "lucent/core/math.h"
#include "lucent/io/image_io.h"

namespace lucent {

const char* to_string(WrapMode mode) {
    switch (mode) {
        case WrapMode::Repeat:
            return "repeat";
        case WrapMode::Clamp:
            return "clamp";
        case WrapMode::Mirror:
            return "mirror";
    }
    return "unknown";
}

static std::vector<unsigned char> read_file_bytes(const std::string& path) {
    SourceLoc loc{path, 0, 0};
    std::error_code ec;
    // fopen succeeds on a folder on Linux and the read fails later with a less helpful message.
    if (std::filesystem::is_directory(path, ec)) throw Error(loc, "cannot read image: is a folder");
    std::FILE* f = std::fopen(path.c_str(), "rb");
    if (!f) throw Error(loc, std::string("cannot open image: ") + std::strerror(errno));
    std::vector<unsigned char> bytes;
    unsigned char buffer[65536];
    size_t n;
    while ((n = std::fread(buffer, 1, sizeof buffer, f)) > 0)
        bytes.insert(bytes.end(), buffer, buffer + n);
    bool failed = std::ferror(f) != 0;
    std::fclose(f);
    if (failed) throw Error(loc, "cannot read image: I/O error");
    return bytes;
}

Image load_image(const std::string& path, bool linear) {
    SourceLoc loc{path, 0, 0};
    std::vector<unsigned char> bytes = read_file_bytes(path);
    if (bytes.empty()) throw Error(loc, "image file is empty");
    return decode_image(bytes.data(), bytes.size(), path, linear);
}

Image decode_image(const unsigned char* data_in, size_t size_in, const std::string& name,
                   bool linear) {
    SourceLoc loc{name, 0, 0};
    if (size_in == 0) throw Error(loc, "image file is empty");
    if (size_in > size_t(INT_MAX)) throw Error(loc, "image file is too large (over 2 GiB)");
    const stbi_uc* data = data_in;
    int size = static_cast<int>(size_in);

    // Another caller may have asked stb to flip images globally; Image keeps row 0 at the top.
    stbi_set_flip_vertically_on_load_thread(0);
    int w = 0, h = 0, channels = 0;
    bool hdr = stbi_is_hdr_from_memory(data, size) != 0;
    // Grey and grey-alpha files have 1 and 2 channels; only those with alpha ask for 4.
    int file_channels = 0;
    bool has_alpha = !hdr && stbi_info_from_memory(data, size, &w, &h, &file_channels) != 0 &&
                     (file_channels == 2 || file_channels == 4);
    const int wanted = has_alpha ? 4 : 3;
    // stb replicates grey into RGB.
    void* decoded =
        hdr ? static_cast<void*>(stbi_loadf_from_memory(data, size, &w, &h, &channels, 3))
            : static_cast<void*>(stbi_load_from_memory(data, size, &w, &h, &channels, wanted));
    if (!decoded) {
        const char* reason = stbi_failure_reason();
        throw Error(loc,
                    std::string("cannot decode image: ") + (reason ? reason : "unknown format"));
    }
    std::unique_ptr<void, void (*)(void*)> owner(decoded, stbi_image_free);
    if (w <= 0 || h <= 0) throw Error(loc, "image has no pixels");

    Image image;
    image.width = w;
    image.height = h;
    size_t count = size_t(w) * size_t(h);
    image.pixels.resize(count);
    if (hdr) {
        // Radiance files hold linear radiance already.
        const float* px = static_cast<const float*>(decoded);
        for (size_t i = 0; i < count; ++i)
            image.pixels[i] = Color(px[3 * i], px[3 * i + 1], px[3 * i + 2]);
    } else {
        // 8-bit files are sRGB-encoded (PNG's and JPEG's default); one pow per code, not per texel.
        static const std::array<float, 256> to_linear = [] {
            std::array<float, 256> table{};
            for (int k = 0; k < 256; ++k) table[k] = srgb_to_linear(k / 255.0f);
            return table;
        }();
        static const std::array<float, 256> as_data = [] {
            std::array<float, 256> table{};
            for (int k = 0; k < 256; ++k) table[k] = k / 255.0f;
            return table;
        }();
        const std::array<float, 256>& decode = linear ? as_data : to_linear;
        const unsigned char* px = static_cast<const unsigned char*>(decoded);
        const size_t n = size_t(wanted);
        for (size_t i = 0; i < count; ++i)
            image.pixels[i] =
                Color(decode[px[n * i]], decode[px[n * i + 1]], decode[px[n * i + 2]]);
        if (has_alpha) {
            image.alpha.resize(count);
            for (size_t i = 0; i < count; ++i) image.alpha[i] = as_data[px[n * i + 3]];
        }
    }
    return image;
}

// Brings a continuous texel coordinate into a range whose floor fits an int (and NaN to 0), so that
// huge or non-finite uv never overflow; repeat and mirror are periodic, so their value is
// unchanged.
static float reduce_coordinate(float x, int n, WrapMode wrap) {
    if (!std::isfinite(x)) return 0;
    switch (wrap) {
        case WrapMode::Repeat:
            return x - n * std::floor(x / n);
        case WrapMode::Mirror:
            return x - 2.0f * n * std::floor(x / (2.0f * n));
        case WrapMode::Clamp:
            return clamp(x, -1.0f, float(n));
    }
    return 0;
}

// The texel index in [0, n) that index i stands for.
static int wrap_index(int i, int n, WrapMode wrap) {
    switch (wrap) {
        case WrapMode::Repeat: {
            int m = i % n;
            return m < 0 ? m + n : m;
        }
        case WrapMode::Mirror: {
            int period = 2 * n;
            int m = i % period;
            if (m < 0) m += period;
            return m < n ? m : period - 1 - m;
        }
        case WrapMode::Clamp:
            return clamp(i, 0, n - 1);
    }
    return 0;
}

// Bilinear filter at texel coordinates (s, t): (0, 0) is the top-left corner of the image and
// texel (x, y) has its centre at (x + 0.5, y + 0.5); texel(x, y) gives the value filtered.
template <typename T, typename Texel>
static T bilinear(const Image& image, float s, float t, WrapMode wrap, const Texel& texel) {
    float x = reduce_coordinate(s - 0.5f, image.width, wrap);
    float y = reduce_coordinate(t - 0.5f, image.height, wrap);
    float x_floor = std::floor(x), y_floor = std::floor(y);
    float fx = x - x_floor, fy = y - y_floor;
    int x0 = static_cast<int>(x_floor), y0 = static_cast<int>(y_floor);
    int xa = wrap_index(x0, image.width, wrap), xb = wrap_index(x0 + 1, image.width, wrap);
    int ya = wrap_index(y0, image.height, wrap), yb = wrap_index(y0 + 1, image.height, wrap);
    T top = texel(xa, ya) * (1 - fx) + texel(xb, ya) * fx;
    T bottom = texel(xa, yb) * (1 - fx) + texel(xb, yb) * fx;
    return top * (1 - fy) + bottom * fy;
}

static bool has_pixels(const Image* image) {
    return image && image->width > 0 && image->height > 0 &&
           image->pixels.size() >= size_t(image->width) * size_t(image->height);
}

static Color evaluate_image(const ImageTexture& texture, const TexCoord& tc) {
    const Image* image = texture.image.get();
    if (!has_pixels(image)) return texture.tint;  // nothing to sample: behave as a white image
    // v runs up from the bottom row (OpenGL and OBJ), image rows run down from the top.
    float s = tc.u * texture.scale_u * image->width;
    float t = (1 - tc.v * texture.scale_v) * image->height;
    Color c = bilinear<Color>(*image, s, t, texture.wrap,
                              [image](int x, int y) { return image->at(x, y); });
    if (texture.channel == 0) c = Color(c.r);
    if (texture.channel == 1) c = Color(c.g);
    if (texture.channel == 2) c = Color(c.b);
    return c * texture.tint;
}

// floor(x) as an integer, with NaN and values beyond the range of long long sent to cell 0
// rather than to undefined behaviour.
static long long cell_index(float x) {
    float f = std::floor(x);
    return std::fabs(f) < 9.0e18f ? static_cast<long long>(f) : 0;
}

static Color evaluate_checker(const CheckerTexture& texture, const TexCoord& tc) {
    float inv = 1.0f / texture.size;
    long long sum;
    if (texture.solid) {
        // Half a cell beneath the surface: a plane lying exactly on a cell boundary would otherwise
        // flip colour with the rounding noise of each hit point.
        float half = 0.5f * texture.size;
        auto cell = [&](float x, float nx) { return cell_index((x - nx * half) * inv); };
        sum = cell(tc.p.x, tc.n.x) + cell(tc.p.y, tc.n.y) + cell(tc.p.z, tc.n.z);
    } else {
        sum = cell_index(tc.u * inv) + cell_index(tc.v * inv);
    }
    return (sum & 1) ? texture.odd : texture.even;
}

static Color evaluate_noise(const NoiseTexture& texture, const TexCoord& tc) {
    int octaves = clamp(texture.octaves, 1, 16);
    float sum = 0, total_amplitude = 0, amplitude = 1, frequency = texture.scale;
    for (int i = 0; i < octaves; ++i) {
        sum += amplitude * perlin_noise(tc.p.x * frequency, tc.p.y * frequency, tc.p.z * frequency);
        total_amplitude += amplitude;
        amplitude *= 0.5f;
        frequency *= 2.0f;
    }
    // Dividing by the total amplitude keeps the sum in the range of one octave, about [-1, 1].
    float t = clamp(0.5f * (sum / total_amplitude + 1.0f), 0.0f, 1.0f);
    return texture.a * (1 - t) + texture.b * t;
}

Color evaluate(const Texture& texture, const TexCoord& tc) {
    struct Visitor {
        const TexCoord& tc;
        Color operator()(const ImageTexture& t) const { return evaluate_image(t, tc); }
        Color operator()(const CheckerTexture& t) const { return evaluate_checker(t, tc); }
        Color operator()(const NoiseTexture& t) const { return evaluate_noise(t, tc); }
    };
    return std::visit(Visitor{tc}, texture);
}

float evaluate_scalar(const Texture& texture, const TexCoord& tc) {
    Color c = evaluate(texture, tc);
    return (c.r + c.g + c.b) * (1.0f / 3.0f);
}

float evaluate_coverage(const Texture& texture, const TexCoord& tc) {
    const auto* it = std::get_if<ImageTexture>(&texture);
    if (!it || !has_pixels(it->image.get()) ||
        it->image->alpha.size() != it->image->pixels.size())
        return evaluate_scalar(texture, tc);
    const Image& image = *it->image;
    float s = tc.u * it->scale_u * image.width;
    float t = (1 - tc.v * it->scale_v) * image.height;
    float a = bilinear<float>(image, s, t, it->wrap, [&image](int x, int y) {
        return image.alpha[size_t(y) * image.width + x];
    });
    return a * (it->tint.r + it->tint.g + it->tint.b) * (1.0f / 3.0f);
}

// Ken Perlin's reference permutation (https://mrl.cs.nyu.edu/~perlin/noise/), written twice so
// that p[p[x] + y + 1] needs no wrapping.
static constexpr std::array<unsigned char, 512> kPerlinPermutation = [] {
    constexpr unsigned char base[256] = {
        151, 160, 137, 91,  90,  15,  131, 13,  201, 95,  96,  53,  194, 233, 7,   225, 140, 36,
        103, 30,  69,  142, 8,   99,  37,  240, 21,  10,  23,  190, 6,   148, 247, 120, 234, 75,
        0,   26,  197, 62,  94,  252, 219, 203, 117, 35,  11,  32,  57,  177, 33,  88,  237, 149,
        56,  87,  174, 20,  125, 136, 171, 168, 68,  175, 74,  165, 71,  134, 139, 48,  27,  166,
        77,  146, 158, 231, 83,  111, 229, 122, 60,  211, 133, 230, 220, 105, 92,  41,  55,  46,
        245, 40,  244, 102, 143, 54,  65,  25,  63,  161, 1,   216, 80,  73,  209, 76,  132, 187,
        208, 89,  18,  169, 200, 196, 135, 130, 116, 188, 159, 86,  164, 100, 109, 198, 173, 186,
        3,   64,  52,  217, 226, 250, 124, 123, 5,   202, 38,  147, 118, 126, 255, 82,  85,  212,
        207, 206, 59,  227, 47,  16,  58,  17,  182, 189, 28,  42,  223, 183, 170, 213, 119, 248,
        152, 2,   44,  154, 163, 70,  221, 153, 101, 155, 167, 43,  172, 9,   129, 22,  39,  253,
        19,  98,  108, 110, 79,  113, 224, 232, 178, 185, 112, 104, 218, 246, 97,  228, 251, 34,
        242, 193, 238, 210, 144, 12,  191, 179, 162, 241, 81,  51,  145, 235, 249, 14,  239, 107,
        49,  192, 214, 31,  181, 199, 106, 157, 184, 84,  204, 176, 115, 121, 50,  45,  127, 4,
        150, 254, 138, 236, 205, 93,  222, 114, 67,  29,  24,  72,  243, 141, 128, 195, 78,  66,
        215, 61,  156, 180};
    std::array<unsigned char, 512> p{};
    for (int i = 0; i < 512; ++i) p[i] = base[i & 255];
    return p;
}();

// 6t^5 - 15t^4 + 10t^3: zero first and second derivatives at 0 and 1, so the noise has no
// visible creases at cell faces (the point of the 2002 paper).
static float fade(float t) { return t * t * t * (t * (t * 6 - 15) + 10); }

static float lerp(float t, float a, float b) { return a + t * (b - a); }

// Dot product with one of the 12 directions from a cube's centre to its edge midpoints, picked
// by the hash's low 4 bits (four of them repeated to make 16), as in the reference code.
static float gradient(int hash, float x, float y, float z) {
    int h = hash & 15;
    float u = h < 8 ? x : y;
    float v = h < 4 ? y : (h == 12 || h == 14 ? x : z);
    return ((h & 1) ? -u : u) + ((h & 2) ? -v : v);
}

// The lattice cell of x modulo 256 and the position inside it. fmod of an integer-valued float is
// exact, so this works for any finite x without converting a huge value to int.
static void lattice(float x, int* cell, float* offset) {
    float x_floor = std::floor(x);
    *offset = x - x_floor;
    *cell = static_cast<int>(std::fmod(x_floor, 256.0f)) & 255;
}

float perlin_noise(float x, float y, float z) {
    if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) return 0;
    int X, Y, Z;
    lattice(x, &X, &x);
    lattice(y, &Y, &y);
    lattice(z, &Z, &z);
    float u = fade(x), v = fade(y), w = fade(z);
    const auto& p = kPerlinPermutation;
    int A = p[X] + Y, AA = p[A] + Z, AB = p[A + 1] + Z;
    int B = p[X + 1] + Y, BA = p[B] + Z, BB = p[B + 1] + Z;
    return lerp(
        w,
        lerp(v, lerp(u, gradient(p[AA], x, y, z), gradient(p[BA], x - 1, y, z)),
             lerp(u, gradient(p[AB], x, y - 1, z), gradient(p[BB], x - 1, y - 1, z))),
        lerp(v, lerp(u, gradient(p[AA + 1], x, y, z - 1), gradient(p[BA + 1], x - 1, y, z - 1)),
             lerp(u, gradient(p[AB + 1], x, y - 1, z - 1),
                  gradient(p[BB + 1], x - 1, y - 1, z - 1))));
}

void sphere_uv(const Point3f& center, const Point3f& p, float* u, float* v) {
    Vector3f d = p - center;
    float r = length(d);
    if (!(r > 0) || !std::isfinite(r)) {
        *u = 0.5f;
        *v = 0.5f;
        return;
    }
    d = d / r;
    // -z: seen from outside with +y up, u grows to the right, so images are not mirrored.
    float uu = 0.5f + std::atan2(-d.z, d.x) * (0.5f / kPi);
    // atan2 reaches +-pi on the seam, where rounding can land just outside [0, 1).
    *u = uu >= 0.0f && uu < 1.0f ? uu : 0.0f;
    *v = 0.5f + std::asin(clamp(d.y, -1.0f, 1.0f)) * (1.0f / kPi);
}

void plane_uv(const Normal3f& n, const Point3f& p, float* u, float* v) {
    float len = length(n);
    if (!(len > 0) || !std::isfinite(len)) {
        *u = 0;
        *v = 0;
        return;
    }
    Vector3f t, b;
    coordinate_system(to_vector(n) * (1.0f / len), &t, &b);
    Vector3f d = to_vector(p);
    *u = dot(d, t);
    *v = dot(d, b);
}

}  // namespace lucent
