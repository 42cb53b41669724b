// SPDX-License-Identifier: MIT
// Parts as EXR files: a preview, the exact sums as 16 UINT channels (four 32-bit words of each
// 128-bit sum), and string attributes; the merge checks them against each other and adds them.
#include "lucent/farm/parts.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>

#include <fmt/format.h>

#include "lucent/app/commands.h"
#include "lucent/core/error.h"
#include "lucent/core/parallel.h"
#include "lucent/io/exr_io.h"
#include "lucent/io/image_io.h"

namespace lucent {
namespace {

const char* const kComponents[4] = {"r", "g", "b", "w"};

std::vector<std::string> sum_channels() {
    std::vector<std::string> names;
    for (const char* c : kComponents)
        for (int word = 0; word < 4; ++word) names.push_back(fmt::format("lucent.sum.{}{}", c, word));
    return names;
}

Fixed128& component(PixelSum& s, int c) { return c < 3 ? s.sum[c] : s.weight; }
const Fixed128& component(const PixelSum& s, int c) { return c < 3 ? s.sum[c] : s.weight; }

// Floats as C99 hexadecimal, so that they come back bit for bit.
std::string hex(float v) { return fmt::format("{:a}", v); }

std::string tone_string(const ToneMapSettings& t) {
    return fmt::format("{} {} {} {} {} {} {} {}", t.op, hex(t.exposure), int(t.auto_exposure),
                       hex(t.key), hex(t.white), hex(t.display_max), hex(t.phi), hex(t.epsilon));
}

std::string sensor_string(const SensorResponse& s) {
    return fmt::format("{} {} {} {} {} {}", hex(s.scale), int(s.vignetting), hex(s.half_w),
                       hex(s.half_h), s.width, s.height);
}

const char* split_name(PartSpec::Split s) {
    return s == PartSpec::Split::Tiles ? "tiles" : "samples";
}

// The header of a part read back; throws Error naming the file if something is off.
struct ReadPart {
    std::string path;
    PartHeader header;
    SampleFilm film{1, 1};
};

ReadPart read_part(const std::string& path) {
    SourceLoc loc{path, 0, 0};
    std::vector<std::string> channels = sum_channels();
    ExrData data = read_exr_data(path, {});
    auto attr = [&](const char* name) -> const std::string& {
        auto it = data.attributes.find(name);
        if (it == data.attributes.end())
            throw Error(loc, std::string("not a Lucent part: no '") + name +
                                 "' in its header (render parts with --part K/N)");
        return it->second;
    };
    ReadPart part;
    part.path = path;
    PartHeader& h = part.header;
    if (!parse_part(attr("lucent.part"), &h.part))
        throw Error(loc, "its part '" + attr("lucent.part") + "' is not K/N");
    const std::string& split = attr("lucent.split");
    if (split != "tiles" && split != "samples") throw Error(loc, "unknown split '" + split + "'");
    h.part.split = split == "tiles" ? PartSpec::Split::Tiles : PartSpec::Split::Samples;
    h.scene = attr("lucent.scene");
    h.scene_hash = std::strtoull(attr("lucent.scene_hash").c_str(), nullptr, 16);
    h.options = attr("lucent.options");
    h.sampler = attr("lucent.sampler");
    if (std::sscanf(attr("lucent.samples").c_str(), "%d %d %d", &h.sample_begin, &h.sample_end,
                    &h.spp) != 3)
        throw Error(loc, "its sample range is unreadable");
    char op[64] = {};
    int auto_exposure = 0;
    ToneMapSettings& t = h.tone;
    if (std::sscanf(attr("lucent.tonemap").c_str(), "%63s %a %d %a %a %a %a %a", op, &t.exposure,
                    &auto_exposure, &t.key, &t.white, &t.display_max, &t.phi, &t.epsilon) != 8)
        throw Error(loc, "its tone settings are unreadable");
    t.op = op;
    t.auto_exposure = auto_exposure != 0;
    int vignetting = 0;
    SensorResponse& s = h.sensor;
    if (std::sscanf(attr("lucent.sensor").c_str(), "%a %d %a %a %d %d", &s.scale, &vignetting,
                    &s.half_w, &s.half_h, &s.width, &s.height) != 6)
        throw Error(loc, "its sensor response is unreadable");
    s.vignetting = vignetting != 0;
    if (s.width != data.width || s.height != data.height)
        throw Error(loc, "its header and its pixels disagree on the image's size");
    // The sums, now that the header is known to be a part's.
    data = read_exr_data(path, channels);
    part.film = SampleFilm(data.width, data.height);
    for (int c = 0; c < 4; ++c) {
        const ExrUints* words[4];
        for (int w = 0; w < 4; ++w) words[w] = &data.uints.at(channels[size_t(c) * 4 + w]);
        for (size_t i = 0; i < part.film.pixels().size(); ++i) {
            UFixed128 v = 0;
            for (int w = 3; w >= 0; --w) v = (v << 32) | (*words[w])[i];
            component(part.film.at(int(i % data.width), int(i / data.width)), c) = Fixed128(v);
        }
    }
    return part;
}

}  // namespace

bool parse_part(const std::string& text, PartSpec* spec) {
    int k = 0, n = 0;
    char tail = 0;
    if (std::sscanf(text.c_str(), "%d/%d%c", &k, &n, &tail) != 2) return false;
    if (n < 1 || k < 1 || k > n || n > (1 << 20)) return false;
    spec->index = k;
    spec->count = n;
    return true;
}

void part_samples(const PartSpec& part, int spp, int* begin, int* end) {
    *begin = int(int64_t(part.index - 1) * spp / part.count);
    *end = int(int64_t(part.index) * spp / part.count);
}

RenderState part_state(const PartSpec& part, int width, int height, int spp) {
    RenderState state(width, height);
    if (part.split == PartSpec::Split::Samples) {
        int begin = 0, end = 0;
        part_samples(part, spp, &begin, &end);
        state.sample_end = end;
        for (PixelProgress& p : state.pixels) {
            p.taken = begin;
            p.done = begin >= end;
        }
        return state;
    }
    const int tiles_x = (width + kTileSize - 1) / kTileSize;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            int tile = (y / kTileSize) * tiles_x + x / kTileSize;
            state.pixels[size_t(y) * width + x].done = tile % part.count != part.index - 1;
        }
    return state;
}

void write_part(const std::string& path, const SampleFilm& film, const PartHeader& h) {
    Film preview = develop(film, h.sensor);
    ExrLayer rgb{"", 3, {}};
    rgb.pixels.reserve(preview.pixels().size() * 3);
    for (const Color& c : preview.pixels()) rgb.pixels.insert(rgb.pixels.end(), {c.r, c.g, c.b});
    std::vector<std::string> names = sum_channels();
    std::vector<ExrUintChannel> sums;
    const size_t n = film.pixels().size();
    for (const std::string& name : names) sums.push_back({name, ExrUints(n)});
    // Rows on all cores: the first writes to the 64 bytes a pixel are most of the cost.
    const int rows = film.height(), width = film.width();
    parallel_for(rows, hardware_threads(), [&](int y, int) {
        for (size_t i = size_t(y) * width, end = i + width; i < end; ++i)
            for (int c = 0; c < 4; ++c) {
                auto v = static_cast<UFixed128>(component(film.pixels()[i], c));
                for (int w = 0; w < 4; ++w)
                    sums[size_t(c) * 4 + w].values[i] = uint32_t(v >> (32 * w));
            }
    });
    std::map<std::string, std::string> attributes = {
        {"lucent.part", fmt::format("{}/{}", h.part.index, h.part.count)},
        {"lucent.split", split_name(h.part.split)},
        {"lucent.scene", h.scene},
        {"lucent.scene_hash", fmt::format("{:016x}", h.scene_hash)},
        {"lucent.options", h.options},
        {"lucent.sampler", h.sampler},
        {"lucent.samples", fmt::format("{} {} {}", h.sample_begin, h.sample_end, h.spp)},
        {"lucent.tonemap", tone_string(h.tone)},
        {"lucent.sensor", sensor_string(h.sensor)},
    };
    std::vector<ExrLayer> layers;  // moved in: a braced list would copy the preview
    layers.push_back(std::move(rgb));
    write_exr(path, film.width(), film.height(), layers, sums, attributes);
}

int run_merge(const MergeArgs& args) {
    try {
        check_writable(args.output);
    } catch (const Error& e) {
        std::fprintf(stderr, "lucent: error: %s\n", e.what());
        return kExitUsage;
    }
    std::vector<ReadPart> parts;
    try {
        for (const std::string& path : args.parts) {
            parts.push_back(read_part(path));
            const ReadPart& p = parts.back();
            const ReadPart& first = parts.front();
            const SourceLoc loc{p.path, 0, 0};
            const PartHeader &h = p.header, &f = first.header;
            if (h.scene_hash != f.scene_hash)
                throw Error(loc, "a part of another scene: " + h.scene + " as it was then, not " +
                                     f.scene + " as " + first.path + " has it");
            if (h.options != f.options)
                throw Error(loc, "rendered with other options than " + first.path + ": " +
                                     h.options + "; there: " + f.options);
            if (h.sensor.width != f.sensor.width || h.sensor.height != f.sensor.height)
                throw Error(loc, "an image of another size than " + first.path);
            if (h.part.split != f.part.split)
                throw Error(loc, std::string("split by ") + split_name(h.part.split) +
                                     ", while " + first.path + " is split by " +
                                     split_name(f.part.split));
            bool same_sequence = h.sampler != "stratified" || h.spp == f.spp;
            if (h.part.split == PartSpec::Split::Tiles && (h.part.count != f.part.count ||
                                                           h.spp != f.spp))
                throw Error(loc, fmt::format("part {}/{} of {} spp does not go with {}'s {}/{} of "
                                             "{} spp", h.part.index, h.part.count, h.spp,
                                             first.path, f.part.index, f.part.count, f.spp));
            if (!same_sequence)
                throw Error(loc, "stratified samples of another sample count than " + first.path +
                                     ": their strata differ, so they cannot be added");
        }
        const ReadPart& first = parts.front();
        const SourceLoc first_loc{first.path, 0, 0};
        std::string what;
        if (first.header.part.split == PartSpec::Split::Tiles) {
            const int n = first.header.part.count;
            std::vector<const ReadPart*> by_index(size_t(n) + 1, nullptr);
            for (const ReadPart& p : parts) {
                int k = p.header.part.index;
                if (by_index[k])
                    throw Error(SourceLoc{p.path, 0, 0},
                                fmt::format("part {}/{} is given twice (also {})", k, n,
                                            by_index[k]->path));
                by_index[k] = &p;
            }
            int have = 0;
            for (int k = 1; k <= n; ++k) {
                if (by_index[k]) {
                    ++have;
                } else if (!args.preview) {
                    throw Error(first_loc, fmt::format("part {}/{} is missing (render it with "
                                                       "--part {}/{}, or merge with --preview)",
                                                       k, n, k, n));
                }
            }
            what = fmt::format("{} of {} tile parts", have, n);
        } else {
            // Sample ranges must not overlap, and must make up [0, S) for the largest spp the
            // parts were split from (any S with --preview).
            std::vector<const ReadPart*> sorted;
            for (const ReadPart& p : parts) sorted.push_back(&p);
            std::sort(sorted.begin(), sorted.end(), [](const ReadPart* a, const ReadPart* b) {
                return a->header.sample_begin < b->header.sample_begin;
            });
            int reached = 0, total = 0, taken = 0;
            for (const ReadPart* p : sorted) {
                const PartHeader& h = p->header;
                total = std::max(total, h.spp);
                if (h.sample_begin < reached)
                    throw Error(SourceLoc{p->path, 0, 0},
                                fmt::format("its samples [{}, {}) overlap those of another part "
                                            "(it is given twice, or splits disagree)",
                                            h.sample_begin, h.sample_end));
                if (h.sample_begin > reached && !args.preview)
                    throw Error(first_loc, fmt::format("samples [{}, {}) of each pixel are "
                                                       "missing: a part is (or merge with "
                                                       "--preview)",
                                                       reached, h.sample_begin));
                reached = h.sample_end;
                taken += h.sample_end - h.sample_begin;
            }
            if (reached < total && !args.preview)
                throw Error(first_loc, fmt::format("samples [{}, {}) of each pixel are missing: "
                                                   "a part is (or merge with --preview)",
                                                   reached, total));
            what = fmt::format("{} samples a pixel from {} parts", taken, parts.size());
        }
        SampleFilm film(first.film.width(), first.film.height());
        for (const ReadPart& p : parts) film.merge(p.film);
        Film image = develop(film, first.header.sensor);
        ToneMapSettings tone = first.header.tone;
        apply_tonemap_args(args.tone, tone);
        write_developed_image(image, args.output, tone, args.tone.encoding);
        if (!args.quiet)
            std::fprintf(stderr, "lucent: merged %s of %s into %s (image hash %016llx)\n",
                         what.c_str(), first.header.scene.c_str(), args.output.c_str(),
                         static_cast<unsigned long long>(image.hash()));
    } catch (const Error& e) {
        std::fprintf(stderr, "%s: error: %s\n", e.loc().to_string().c_str(), e.message().c_str());
        return kExitBadInput;
    }
    return 0;
}

}  // namespace lucent
