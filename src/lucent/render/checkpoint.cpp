// SPDX-License-Identifier: MIT
// A small binary format, little-endian as the machines that write it: magic and version, the
// key, the size and passes, then per pixel its sums and progress, then a checksum (XXH3).
#include "lucent/render/checkpoint.h"

#include <cstring>
#include <fstream>
#include <iterator>
#include <type_traits>
#include <vector>

#include <fmt/format.h>

#include "lucent/core/error.h"
#include "lucent/core/hash.h"
#include "lucent/io/file_io.h"

namespace lucent {
namespace {

constexpr char kMagic[8] = {'L', 'U', 'C', 'E', 'N', 'T', 'C', 'K'};
constexpr uint32_t kVersion = 3;  // 2: fixed-point sums; 3: XXH3 checksum and scene hash

class Writer {
public:
    template <typename T>
    void put(const T& v) {
        static_assert(std::is_trivially_copyable_v<T>);
        const char* p = reinterpret_cast<const char*>(&v);
        bytes.append(p, sizeof v);
    }
    void put_string(const std::string& s) {
        put(uint64_t(s.size()));
        bytes += s;
    }
    std::string bytes;
};

class Reader {
public:
    Reader(const std::string& bytes, const std::string& path) : m_bytes(bytes), m_path(path) {}
    template <typename T>
    T get() {
        T v;
        need(sizeof v);
        std::memcpy(&v, m_bytes.data() + m_at, sizeof v);
        m_at += sizeof v;
        return v;
    }
    std::string get_string() {
        uint64_t n = get<uint64_t>();
        need(n);
        std::string s = m_bytes.substr(m_at, n);
        m_at += n;
        return s;
    }

private:
    void need(uint64_t n) const {
        if (n > m_bytes.size() - m_at)
            throw Error(SourceLoc{m_path, 0, 0}, "the checkpoint is truncated");
    }
    const std::string& m_bytes;
    std::string m_path;
    size_t m_at = 0;
};

}  // namespace

uint64_t hash_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(SourceLoc{path, 0, 0}, "cannot open");
    StreamHash h;
    std::vector<char> piece(1 << 16);
    while (in.read(piece.data(), static_cast<std::streamsize>(piece.size())) || in.gcount() > 0)
        h.add(piece.data(), static_cast<size_t>(in.gcount()));
    if (in.bad()) throw Error(SourceLoc{path, 0, 0}, "read error");
    return h.value();
}

std::string checkpoint_path(const std::string& output) { return output + ".checkpoint"; }

void write_checkpoint(const std::string& path, const RenderState& state, const CheckpointKey& key) {
    Writer w;
    w.bytes.append(kMagic, sizeof kMagic);
    w.put(kVersion);
    w.put(key.scene_hash);
    w.put_string(key.options);
    w.put(int32_t(state.film.width()));
    w.put(int32_t(state.film.height()));
    w.put(int32_t(state.passes));
    w.put(state.sample_end);
    for (size_t i = 0; i < state.pixels.size(); ++i) {
        const PixelSum& s = state.film.pixels()[i];
        const PixelProgress& p = state.pixels[i];
        const PixelSpread spread = state.spread.empty() ? PixelSpread() : state.spread[i];
        for (int c = 0; c < 3; ++c) w.put(s.sum[c]);
        w.put(s.weight);
        w.put(p.taken);
        w.put(spread.n);
        w.put(spread.mean);
        w.put(spread.m2);
        w.put(p.done);
    }
    w.put(hash_bytes(w.bytes.data(), w.bytes.size()));
    write_file_atomically(path, w.bytes);
}

RenderState read_checkpoint(const std::string& path, const CheckpointKey& key, int width,
                            int height) {
    const SourceLoc loc{path, 0, 0};
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(loc, "no checkpoint to resume from (a stopped render writes one here)");
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (bytes.size() < sizeof kMagic + sizeof(uint64_t) ||
        std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0)
        throw Error(loc, "not a Lucent checkpoint");
    Reader r(bytes, path);
    r.get<uint64_t>();  // the magic
    // The version before the checksum: another version's checksum may be computed otherwise.
    if (uint32_t version = r.get<uint32_t>(); version != kVersion)
        throw Error(loc, fmt::format("checkpoint version {} (this Lucent reads {})", version, kVersion));
    uint64_t stored;
    std::memcpy(&stored, bytes.data() + bytes.size() - sizeof stored, sizeof stored);
    if (stored != hash_bytes(bytes.data(), bytes.size() - sizeof stored))
        throw Error(loc, "the checkpoint is corrupt (its checksum does not match)");
    if (r.get<uint64_t>() != key.scene_hash)
        throw Error(loc, "the checkpoint was made for another scene (the scene file changed)");
    std::string options = r.get_string();
    if (options != key.options)
        throw Error(loc, "the checkpoint was made with other options: " + options +
                             "; now: " + key.options);
    int32_t w = r.get<int32_t>(), h = r.get<int32_t>();
    if (w != width || h != height)
        throw Error(loc, fmt::format("the checkpoint is of a {} x {} image, not {} x {}", w, h,
                                     width, height));
    RenderState state(width, height);
    state.passes = r.get<int32_t>();
    state.sample_end = r.get<int32_t>();
    for (size_t i = 0; i < state.pixels.size(); ++i) {
        PixelSum& s = state.film.at(int(i % width), int(i / width));
        PixelProgress& p = state.pixels[i];
        PixelSpread spread;
        for (int c = 0; c < 3; ++c) s.sum[c] = r.get<Fixed128>();
        s.weight = r.get<Fixed128>();
        p.taken = r.get<int32_t>();
        spread.n = r.get<int32_t>();
        spread.mean = r.get<double>();
        spread.m2 = r.get<double>();
        p.done = r.get<int32_t>();
        // Only an adaptive render's checkpoint holds spreads; the others' are all zero.
        if (spread.n != 0 || spread.mean != 0 || spread.m2 != 0) {
            if (state.spread.empty()) state.spread = ZeroedVector<PixelSpread>(state.pixels.size());
            state.spread[i] = spread;
        }
    }
    return state;
}

}  // namespace lucent
