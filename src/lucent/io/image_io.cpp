// SPDX-License-Identifier: MIT
// Image encoders (PNG through zlib, PFM and PPM by hand; stb_image reads), atomic writes by rename.
#include "lucent/io/image_io.h"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <random>
#include <vector>

#include <stb/stb_image.h>
#include <stb/stb_image_write.h>
#include <zlib.h>

#include "lucent/core/error.h"
#include "lucent/core/math.h"
#include "lucent/core/parallel.h"
#include "lucent/io/exr_io.h"
#include "lucent/io/file_io.h"

namespace lucent {
namespace fs = std::filesystem;

ImageFormat image_format_for(const std::string& path) {
    std::string ext = lower_extension(path);
    if (ext == ".png") return ImageFormat::Png;
    if (ext == ".pfm") return ImageFormat::Pfm;
    if (ext == ".ppm") return ImageFormat::Ppm;
    if (ext == ".exr") return ImageFormat::Exr;
    if (ext == ".jpg" || ext == ".jpeg") return ImageFormat::Jpeg;
    throw Error(SourceLoc{path, 0, 0},
                "unknown image format '" + ext + "' (use .png, .jpg, .pfm, .ppm or .exr)");
}

float linear_to_srgb(float v) {
    if (!(v > 0)) return 0;  // also maps NaN to 0
    if (v >= 1) return 1;
    return v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1 / 2.4f) - 0.055f;
}

float srgb_to_linear(float v) {
    return v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f);
}

// Exact 8-bit sRGB encoding without a pow per channel. threshold[k] is the smallest linear
// value whose code is k + 1. Buckets of 1/16384 are narrower than the smallest step between
// thresholds (about 1/3300 near black), so a bucket holds at most one threshold: the code is the
// bucket's first code, plus one if v lies past that threshold.
class SrgbEncoder {
public:
    SrgbEncoder() {
        for (int k = 0; k < 255; ++k) {
            float lo = 0, hi = 1;
            for (int i = 0; i < 60; ++i) {
                float mid = 0.5f * (lo + hi);
                (std::lround(linear_to_srgb(mid) * 255.0f) >= k + 1 ? hi : lo) = mid;
            }
            m_threshold[k] = hi;
        }
        m_threshold[255] = kInfinity;
        int code = 0;
        for (int b = 0; b < kBuckets; ++b) {
            float start = float(b) / kBuckets;
            while (code < 255 && m_threshold[code] <= start) ++code;
            m_bucket[b] = static_cast<unsigned char>(code);
        }
    }
    unsigned char operator()(float v) const {
        if (!(v > 0)) return 0;  // also NaN
        if (v >= 1) return 255;
        unsigned char code = m_bucket[static_cast<int>(v * kBuckets)];
        return code + (v >= m_threshold[code]);
    }

private:
    static constexpr int kBuckets = 16384;
    float m_threshold[256];
    unsigned char m_bucket[kBuckets];
};

// One row of sRGB codes: 8 bits a channel, or 16 bits big-endian as PNG and PPM store them.
static void encode_row(const Film& film, int y, float scale, int bit_depth, unsigned char* dst) {
    static const SrgbEncoder to_byte;
    const Color* c = &film.at(0, y);
    const int w = film.width();
    if (bit_depth == 8) {
        for (int x = 0; x < w; ++x, dst += 3) {
            dst[0] = to_byte(c[x].r * scale);
            dst[1] = to_byte(c[x].g * scale);
            dst[2] = to_byte(c[x].b * scale);
        }
        return;
    }
    for (int x = 0; x < w; ++x)
        for (float v : {c[x].r, c[x].g, c[x].b}) {
            long code = std::lround(linear_to_srgb(v * scale) * 65535.0f);
            *dst++ = static_cast<unsigned char>(code >> 8);
            *dst++ = static_cast<unsigned char>(code & 0xff);
        }
}

static size_t row_bytes(const Film& film, int bit_depth) {
    return size_t(film.width()) * 3 * (bit_depth / 8);
}

static std::vector<unsigned char> encode_rgb(const Film& film, float scale, int bit_depth) {
    const size_t row = row_bytes(film, bit_depth);
    std::vector<unsigned char> rgb(row * film.height());
    for (int y = 0; y < film.height(); ++y)
        encode_row(film, y, scale, bit_depth, rgb.data() + row * y);
    return rgb;
}

static void put_u32(std::vector<unsigned char>& out, uint32_t v) {
    for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<unsigned char>(v >> shift));
}

// A chunk written in place: its length and type, then (the caller) its `size` bytes of data,
// then end_chunk's CRC over the type and the data.
static size_t begin_chunk(std::vector<unsigned char>& out, const char* type, size_t size) {
    put_u32(out, static_cast<uint32_t>(size));
    const size_t start = out.size();
    out.insert(out.end(), type, type + 4);
    return start;
}

static void end_chunk(std::vector<unsigned char>& out, size_t start) {
    uLong crc = crc32(0L, out.data() + start, static_cast<uInt>(out.size() - start));
    put_u32(out, static_cast<uint32_t>(crc));
}

static void put_chunk(std::vector<unsigned char>& out, const char* type, const unsigned char* data,
                      size_t size) {
    const size_t start = begin_chunk(out, type, size);
    out.insert(out.end(), data, data + size);
    end_chunk(out, start);
}

// The PNG's zlib stream is deflated in strips of about 256 KiB of filtered rows, on all cores,
// as pigz does: each strip but the last ends with a sync flush (so the pieces concatenate into
// one stream) and starts primed with the 32 KiB before it, so the file barely grows. The strip
// size depends on the width only: the bytes are the same at any thread count.
constexpr size_t kPngStripBytes = size_t(256) << 10;
constexpr int kPngLevel = 3;  // zlib's fast levels: rendered images gain little from more

// A raw deflate stream at kPngLevel, made once a thread: each new stream allocates about
// 256 KiB, fresh pages that the kernel zeroes at every strip.
struct Deflater {
    z_stream z{};
    Deflater() {
        if (deflateInit2(&z, kPngLevel, Z_DEFLATED, -15, 8, Z_DEFAULT_STRATEGY) != Z_OK)
            throw Error("PNG compression failed (zlib)");
    }
    ~Deflater() { deflateEnd(&z); }
    Deflater(const Deflater&) = delete;
    Deflater& operator=(const Deflater&) = delete;
};

// Deflates data[begin, end) (what precedes begin, up to 32 KiB, primes the dictionary) into
// out, which compressBound sized, and returns the bytes written. The stream is reset first: the
// bytes are those of a new one.
static size_t deflate_strip(Deflater& deflater, const unsigned char* data, size_t begin,
                            size_t end, bool last, unsigned char* out, size_t out_size) {
    z_stream& z = deflater.z;
    if (deflateReset(&z) != Z_OK) throw Error("PNG compression failed (zlib)");
    const size_t dictionary = std::min<size_t>(begin, 32768);
    if (dictionary > 0)
        deflateSetDictionary(&z, data + begin - dictionary, static_cast<uInt>(dictionary));
    z.next_in = const_cast<unsigned char*>(data + begin);
    z.avail_in = static_cast<uInt>(end - begin);
    z.next_out = out;
    z.avail_out = static_cast<uInt>(out_size);
    const int rc = deflate(&z, last ? Z_FINISH : Z_SYNC_FLUSH);
    const bool ok = z.avail_in == 0 && rc == (last ? Z_STREAM_END : Z_OK);
    const size_t written = out_size - z.avail_out;
    if (!ok) throw Error("PNG compression failed (zlib)");
    return written;
}

// Row y of the image, filtered for PNG into dst (row + 1 bytes): its filter type, then the row,
// or for "up" its bytes less those of the row above (prev, encoded), mod 256.
static void filter_row(int y, const unsigned char* cur, const unsigned char* prev, size_t row,
                       unsigned char* dst) {
    dst[0] = y == 0 ? 0 : 2;  // none for the first row, then "up"
    if (y == 0) {
        std::memcpy(dst + 1, cur, row);
        return;
    }
    // Local pointers and length: a store through unsigned char* may alias what a caller's
    // lambda captures by reference, which kept this loop scalar, reloading the length at every
    // byte.
    const unsigned char* __restrict c = cur;
    const unsigned char* __restrict a = prev;
    unsigned char* __restrict out = dst + 1;
    const size_t n = row;
    for (size_t i = 0; i < n; ++i) out[i] = static_cast<unsigned char>(c[i] - a[i]);
}

// PNG (RFC 2083) with zlib at a fast level and the "up" filter on every row: a quarter of the
// time of stb's encoder on rendered images, for files of about the same size. The filters work
// on bytes, so 16-bit samples take the same path with twice the bytes per row. Rows are
// encoded, filtered and deflated in parallel strips, each in its thread's own buffers: the
// filtered image is never whole in memory, so that a render does not fault in (and the kernel
// zero) 3 MiB of fresh pages for it at 1024x1024, nor 3 MiB more of deflate's output.
static std::vector<unsigned char> encode_png(const Film& film, float scale, int bit_depth) {
    const int w = film.width(), h = film.height();
    const size_t row = row_bytes(film, bit_depth);
    const size_t filtered_row = row + 1;
    const int strip_rows = static_cast<int>(std::max<size_t>(1, kPngStripBytes / filtered_row));
    const int strips = (h + strip_rows - 1) / strip_rows;
    const int threads = std::min(strips, hardware_threads());
    // The rows before a strip that its dictionary (the 32 KiB of filtered bytes before it)
    // reaches into: encoded again by the strip, to the same bytes.
    const int dictionary_rows = static_cast<int>((32768 + filtered_row - 1) / filtered_row);
    // Sized once for the largest strip and never zeroed: only what is written is touched.
    const size_t most_filtered = filtered_row * size_t(std::min(h, strip_rows + dictionary_rows));
    const size_t most_out = compressBound(static_cast<uLong>(filtered_row * strip_rows)) + 64;
    struct Scratch {
        std::unique_ptr<unsigned char[]> filtered;
        std::vector<unsigned char> prev, cur;
        std::unique_ptr<Deflater> deflater;
    };
    std::vector<Scratch> scratch(threads);
    // Each strip's deflated bytes, in a buffer of its own that is not zeroed (only the bytes
    // deflate writes are touched), copied once into the file's bytes below.
    struct Piece {
        std::unique_ptr<unsigned char[]> bytes;
        size_t size = 0;
    };
    std::vector<Piece> pieces(strips);
    std::vector<uLong> adlers(strips);
    parallel_for(strips, threads, [&](int s, int thread) {
        Scratch& k = scratch[thread];
        if (!k.filtered) {
            k.filtered = std::make_unique_for_overwrite<unsigned char[]>(most_filtered);
            k.deflater = std::make_unique<Deflater>();
            k.prev.resize(row);
            k.cur.resize(row);
        }
        const int y0 = s * strip_rows, y1 = std::min(h, y0 + strip_rows);
        const int first = std::max(0, y0 - dictionary_rows);
        if (first > 0) encode_row(film, first - 1, scale, bit_depth, k.prev.data());
        for (int y = first; y < y1; ++y) {
            encode_row(film, y, scale, bit_depth, k.cur.data());
            filter_row(y, k.cur.data(), k.prev.data(), row,
                       k.filtered.get() + filtered_row * size_t(y - first));
            std::swap(k.prev, k.cur);
        }
        const size_t begin = filtered_row * size_t(y0 - first);
        const size_t end = filtered_row * size_t(y1 - first);
        pieces[s].bytes = std::make_unique_for_overwrite<unsigned char[]>(most_out);
        pieces[s].size = deflate_strip(*k.deflater, k.filtered.get(), begin, end,
                                       s == strips - 1, pieces[s].bytes.get(), most_out);
        adlers[s] = adler32(1L, k.filtered.get() + begin, static_cast<uInt>(end - begin));
    });
    // The Adler-32 of all filtered bytes, combined from the strips'.
    uLong adler = adlers[0];
    size_t deflated = 0;
    for (int s = 0; s < strips; ++s) {
        deflated += pieces[s].size;
        if (s > 0) {
            const int rows = std::min(h, (s + 1) * strip_rows) - s * strip_rows;
            adler = adler32_combine(adler, adlers[s],
                                    static_cast<z_off_t>(filtered_row * size_t(rows)));
        }
    }
    // The file's bytes in one buffer of their exact size: the signature, four small chunks,
    // IDAT (the zlib stream: its header, the strips, the Adler-32) and IEND.
    const size_t idat = 2 + deflated + 4;
    std::vector<unsigned char> out = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
    out.reserve(8 + (12 + 13) + (12 + 1) + (12 + 4) + (12 + 32) + (12 + idat) + 12);
    auto be32 = [](unsigned char* at, uint32_t v) {
        for (int b = 0; b < 4; ++b) at[b] = static_cast<unsigned char>(v >> (24 - 8 * b));
    };
    unsigned char ihdr[13];
    be32(ihdr, static_cast<uint32_t>(w));
    be32(ihdr + 4, static_cast<uint32_t>(h));
    ihdr[8] = static_cast<unsigned char>(bit_depth);  // bits per channel
    ihdr[9] = 2;   // RGB
    ihdr[10] = 0;  // deflate
    ihdr[11] = 0;  // adaptive filtering, per row
    ihdr[12] = 0;  // not interlaced
    put_chunk(out, "IHDR", ihdr, sizeof ihdr);
    // The colour space: sRGB (perceptual intent), and for readers that do not know the sRGB
    // chunk, the gAMA and cHRM values the PNG specification (11.3.3.5) pairs with it.
    const unsigned char intent = 0;
    put_chunk(out, "sRGB", &intent, 1);
    unsigned char gamma[4];
    be32(gamma, 45455);
    put_chunk(out, "gAMA", gamma, 4);
    const uint32_t chromaticities[8] = {31270, 32900, 64000, 33000, 30000, 60000, 15000, 6000};
    unsigned char chrm[32];
    for (int i = 0; i < 8; ++i) be32(chrm + 4 * i, chromaticities[i]);
    put_chunk(out, "cHRM", chrm, sizeof chrm);
    // IDAT, written in place: the zlib wrapper (RFC 1950) with the header zlib writes at this
    // level around the strips.
    const size_t idat_start = begin_chunk(out, "IDAT", idat);
    uint32_t zlib_header = (Z_DEFLATED + (7 << 4)) << 8 | (kPngLevel < 6 ? 1 : 2) << 6;
    zlib_header += 31 - zlib_header % 31;
    out.push_back(static_cast<unsigned char>(zlib_header >> 8));
    out.push_back(static_cast<unsigned char>(zlib_header & 0xff));
    for (const Piece& piece : pieces)
        out.insert(out.end(), piece.bytes.get(), piece.bytes.get() + piece.size);
    put_u32(out, static_cast<uint32_t>(adler));
    end_chunk(out, idat_start);
    put_chunk(out, "IEND", nullptr, 0);
    return out;
}

// Baseline JPEG through stb_image_write, 4:2:0 chroma below quality 90 as stb chooses.
static std::vector<unsigned char> encode_jpeg(const std::vector<unsigned char>& rgb, int w, int h,
                                              int quality) {
    std::vector<unsigned char> out;
    auto append = [](void* context, void* data, int size) {
        auto* bytes = static_cast<std::vector<unsigned char>*>(context);
        bytes->insert(bytes->end(), static_cast<unsigned char*>(data),
                      static_cast<unsigned char*>(data) + size);
    };
    if (!stbi_write_jpg_to_func(append, &out, w, h, 3, rgb.data(), std::clamp(quality, 1, 100)))
        throw Error("JPEG encoding failed");
    return out;
}

static std::vector<unsigned char> encode(const Film& film, ImageFormat format, float scale,
                                         const ImageEncoding& encoding) {
    const bool deep = encoding.bit_depth == 16;
    std::vector<unsigned char> out;
    int w = film.width(), h = film.height();
    switch (format) {
        case ImageFormat::Png:
            out = encode_png(film, scale, deep ? 16 : 8);
            break;
        case ImageFormat::Jpeg:
            out = encode_jpeg(encode_rgb(film, scale, 8), w, h, encoding.jpeg_quality);
            break;
        case ImageFormat::Ppm: {
            std::string header = "P6\n" + std::to_string(w) + " " + std::to_string(h) +
                                 (deep ? "\n65535\n" : "\n255\n");
            out.assign(header.begin(), header.end());
            std::vector<unsigned char> rgb = encode_rgb(film, scale, deep ? 16 : 8);
            out.insert(out.end(), rgb.begin(), rgb.end());
            break;
        }
        case ImageFormat::Pfm: {
            // Negative scale marks little-endian data; rows run bottom to top.
            std::string header = "PF\n" + std::to_string(w) + " " + std::to_string(h) + "\n-1.0\n";
            out.assign(header.begin(), header.end());
            size_t offset = out.size();
            out.resize(offset + size_t(w) * h * 3 * sizeof(float));
            unsigned char* dst = out.data() + offset;
            for (int y = h - 1; y >= 0; --y) {
                for (int x = 0; x < w; ++x, dst += 3 * sizeof(float)) {
                    const Color& c = film.at(x, y);
                    float v[3] = {c.r * scale, c.g * scale, c.b * scale};
                    std::memcpy(dst, v, sizeof v);
                }
            }
            break;
        }
        case ImageFormat::Exr:
            break;  // written by write_exr, which encodes its own layers
    }
    return out;
}

std::vector<unsigned char> encode_image(const Film& film, ImageFormat format, float exposure,
                                        const ImageEncoding& encoding) {
    if (format == ImageFormat::Exr)
        throw Error("EXR is written to files only (write_image)");
    return encode(film, format, std::exp2(exposure), encoding);
}

void check_writable(const std::string& path) {
    image_format_for(path);
    check_output_path(path);
}

void write_image(const Film& film, const std::string& path, float exposure,
                 const ImageEncoding& encoding) {
    if (encoding.bit_depth != 8 && encoding.bit_depth != 16)
        throw Error(SourceLoc{path, 0, 0}, "bit depth must be 8 or 16");
    ImageFormat format = image_format_for(path);
    if (format == ImageFormat::Exr) {
        const float scale = std::exp2(exposure);
        ExrLayer beauty{"", 3, {}};
        beauty.pixels.reserve(film.pixels().size() * 3);
        for (const Color& c : film.pixels())
            beauty.pixels.insert(beauty.pixels.end(), {c.r * scale, c.g * scale, c.b * scale});
        std::vector<ExrLayer> layers;  // moved in: a braced list would copy the 12 bytes a pixel
        layers.push_back(std::move(beauty));
        write_exr(path, film.width(), film.height(), layers);
        return;
    }
    std::vector<unsigned char> bytes = encode(film, format, std::exp2(exposure), encoding);
    write_file_atomically(path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

static Film read_pfm(const std::string& path, const std::string& data) {
    char kind[3] = {};
    int w = 0, h = 0, consumed = 0;
    float scale = 0;
    if (std::sscanf(data.c_str(), "%2s %d %d %f%n", kind, &w, &h, &scale, &consumed) != 4 ||
        std::string(kind) != "PF" || w <= 0 || h <= 0)
        throw Error(SourceLoc{path, 0, 0}, "not an RGB PFM file");
    size_t offset = size_t(consumed) + 1;
    if (data.size() < offset + size_t(w) * h * 12) throw Error(SourceLoc{path, 0, 0}, "truncated PFM");
    Film film(w, h);
    const char* p = data.data() + offset;
    for (int y = h - 1; y >= 0; --y)
        for (int x = 0; x < w; ++x, p += 12) {
            float v[3];
            std::memcpy(v, p, 12);
            film.at(x, y) = Color(v[0], v[1], v[2]);
        }
    return film;
}

// Radiance's RGBE (.hdr) through stb_image, which returns linear floats as written.
static Film read_hdr(const std::string& path, const std::string& data) {
    int w, h, n;
    float* pixels = stbi_loadf_from_memory(reinterpret_cast<const unsigned char*>(data.data()),
                                           static_cast<int>(data.size()), &w, &h, &n, 3);
    if (!pixels)
        throw Error(SourceLoc{path, 0, 0},
                    std::string("cannot decode Radiance HDR image: ") + stbi_failure_reason());
    Film film(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const float* p = pixels + (size_t(y) * w + x) * 3;
            film.at(x, y) = Color(p[0], p[1], p[2]);
        }
    stbi_image_free(pixels);
    return film;
}

Film read_image(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(SourceLoc{path, 0, 0}, "cannot open image");
    if (lower_extension(path) == ".hdr") {
        std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        return read_hdr(path, data);
    }
    if (image_format_for(path) == ImageFormat::Exr) return read_exr(path);
    std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (image_format_for(path) == ImageFormat::Pfm) return read_pfm(path, data);
    int w, h, n;
    unsigned char* pixels = stbi_load_from_memory(reinterpret_cast<const unsigned char*>(data.data()),
                                                  static_cast<int>(data.size()), &w, &h, &n, 3);
    if (!pixels) throw Error(SourceLoc{path, 0, 0}, std::string("cannot decode image: ") + stbi_failure_reason());
    Film film(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const unsigned char* p = pixels + (size_t(y) * w + x) * 3;
            film.at(x, y) = Color(srgb_to_linear(p[0] / 255.0f), srgb_to_linear(p[1] / 255.0f),
                                  srgb_to_linear(p[2] / 255.0f));
        }
    stbi_image_free(pixels);
    return film;
}

}  // namespace lucent
