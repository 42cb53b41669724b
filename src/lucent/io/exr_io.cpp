// SPDX-License-Identifier: MIT
// EXR through the OpenEXR C++ library, encoded into and decoded from memory so that the bytes go
// through the same atomic writer as the other formats and every failure names the file.
#include "lucent/io/exr_io.h"

#include <OpenEXR/Iex.h>
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfIO.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfStandardAttributes.h>
#include <OpenEXR/ImfStringAttribute.h>

#include <cstring>
#include <exception>
#include <fstream>
#include <iterator>
#include <set>

#include "lucent/core/error.h"
#include "lucent/io/file_io.h"

namespace lucent {
namespace {

// An Imf::OStream into a growing string; OpenEXR seeks back to fill in the line offset table.
class MemoryOStream : public Imf::OStream {
public:
    explicit MemoryOStream(const std::string& name) : Imf::OStream(name.c_str()) {}
    void write(const char c[], int n) override {
        if (m_pos + n > m_bytes.size()) m_bytes.resize(m_pos + n);
        std::memcpy(m_bytes.data() + m_pos, c, size_t(n));
        m_pos += size_t(n);
    }
    uint64_t tellp() override { return m_pos; }
    void seekp(uint64_t pos) override { m_pos = pos; }
    const std::string& bytes() const { return m_bytes; }

private:
    std::string m_bytes;
    size_t m_pos = 0;
};

// An Imf::IStream over a file's bytes, read whole: a short file fails here, not in the library.
class MemoryIStream : public Imf::IStream {
public:
    MemoryIStream(const std::string& name, const std::string& bytes)
        : Imf::IStream(name.c_str()), m_bytes(bytes) {}
    bool read(char c[], int n) override {
        if (n < 0 || m_pos > m_bytes.size() || size_t(n) > m_bytes.size() - m_pos)
            throw Iex::InputExc("unexpected end of file");
        std::memcpy(c, m_bytes.data() + m_pos, size_t(n));
        m_pos += size_t(n);
        return m_pos < m_bytes.size();
    }
    uint64_t tellg() override { return m_pos; }
    void seekg(uint64_t pos) override { m_pos = pos; }

private:
    const std::string& m_bytes;
    size_t m_pos = 0;
};

// The channel names of a layer, in the order of its interleaved values.
std::vector<std::string> channel_names(const ExrLayer& layer) {
    std::string prefix = layer.name.empty() ? "" : layer.name + ".";
    if (layer.channels == 1) return {prefix + "Y"};
    return {prefix + "R", prefix + "G", prefix + "B"};
}

// Same limit as the renderer's: 2^28 pixels of three floats are 3 GiB.
constexpr int64_t kMaxPixels = int64_t(1) << 28;

// Reads the EXR file at path whole, opens it and calls body(file, window, width, height),
// with the size checked; the library's exceptions become Errors naming the path.
template <typename Body>
auto with_exr_file(const std::string& path, Body&& body) {
    SourceLoc loc{path, 0, 0};
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(loc, "cannot open image");
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (in.bad()) throw Error(loc, "read error");
    try {
        MemoryIStream stream(path, bytes);
        Imf::InputFile file(stream);
        const Imath::Box2i window = file.header().dataWindow();
        const int64_t w = int64_t(window.max.x) - window.min.x + 1;
        const int64_t h = int64_t(window.max.y) - window.min.y + 1;
        if (w <= 0 || h <= 0 || w * h > kMaxPixels)
            throw Error(loc, "EXR image of " + std::to_string(w) + " x " + std::to_string(h) +
                                 " pixels is empty or too large (at most 2^28 pixels)");
        return body(file, window, int(w), int(h));
    } catch (const Error&) {
        throw;
    } catch (const std::bad_alloc&) {
        throw;
    } catch (const std::exception& e) {
        throw Error(loc, std::string("not a valid EXR image: ") + e.what());
    }
}

}  // namespace

void write_exr(const std::string& path, int width, int height, const std::vector<ExrLayer>& layers,
               const std::vector<ExrUintChannel>& uints,
               const std::map<std::string, std::string>& attributes) {
    SourceLoc loc{path, 0, 0};
    if (width <= 0 || height <= 0 || int64_t(width) * height > kMaxPixels)
        throw Error(loc, "cannot write an EXR image of " + std::to_string(width) + " x " +
                             std::to_string(height) + " pixels");
    if (layers.empty()) throw Error(loc, "no layers to write to the EXR image");
    Imf::Header header(width, height);
    header.compression() = Imf::ZIP_COMPRESSION;
    // The colour space of the values: linear Rec. 709 / sRGB primaries with a D65 white (the
    // Chromaticities default), so that readers need not guess.
    Imf::addChromaticities(header, Imf::Chromaticities());
    Imf::FrameBuffer frame;
    std::set<std::string> seen;
    const size_t pixel_count = size_t(width) * height;
    for (const ExrLayer& layer : layers) {
        const std::string shown =
            layer.name.empty() ? "the main layer" : "layer '" + layer.name + "'";
        if (layer.channels != 1 && layer.channels != 3)
            throw Error(loc, shown + " has " + std::to_string(layer.channels) +
                                 " channels (EXR layers here have 1 or 3)");
        if (layer.pixels.size() != pixel_count * layer.channels)
            throw Error(loc, shown + " has " + std::to_string(layer.pixels.size()) +
                                 " values, not width x height x channels = " +
                                 std::to_string(pixel_count * layer.channels));
        if (!seen.insert(layer.name).second) throw Error(loc, shown + " is given twice");
        std::vector<std::string> names = channel_names(layer);
        const size_t x_stride = sizeof(float) * layer.channels;
        for (size_t c = 0; c < names.size(); ++c) {
            header.channels().insert(names[c], Imf::Channel(Imf::FLOAT));
            // The library only reads through the slice; the cast is its API's.
            char* base = reinterpret_cast<char*>(const_cast<float*>(layer.pixels.data() + c));
            frame.insert(names[c], Imf::Slice(Imf::FLOAT, base, x_stride, x_stride * width));
        }
    }
    for (const ExrUintChannel& channel : uints) {
        if (channel.values.size() != pixel_count)
            throw Error(loc, "channel '" + channel.name + "' has " +
                                 std::to_string(channel.values.size()) + " values, not " +
                                 std::to_string(pixel_count));
        header.channels().insert(channel.name, Imf::Channel(Imf::UINT));
        char* base = reinterpret_cast<char*>(const_cast<uint32_t*>(channel.values.data()));
        frame.insert(channel.name, Imf::Slice(Imf::UINT, base, sizeof(uint32_t),
                                              sizeof(uint32_t) * width));
    }
    for (const auto& [name, value] : attributes)
        header.insert(name, Imf::StringAttribute(value));
    MemoryOStream out(path);
    try {
        Imf::OutputFile file(out, header);
        file.setFrameBuffer(frame);
        file.writePixels(height);
    } catch (const std::exception& e) {
        throw Error(loc, std::string("cannot encode EXR image: ") + e.what());
    }
    write_file_atomically(path, out.bytes());
}

Film read_exr(const std::string& path) {
    SourceLoc loc{path, 0, 0};
    return with_exr_file(path, [&](Imf::InputFile& file, const Imath::Box2i& window, int w, int h) {
        const Imf::ChannelList& channels = file.header().channels();
        std::vector<std::string> wanted;
        if (channels.findChannel("R") && channels.findChannel("G") && channels.findChannel("B")) {
            wanted = {"R", "G", "B"};
        } else if (channels.findChannel("Y")) {
            wanted = {"Y", "Y", "Y"};
        } else {
            std::string listed;
            for (auto it = channels.begin(); it != channels.end(); ++it)
                listed += std::string(listed.empty() ? "" : ", ") + it.name();
            throw Error(loc, "EXR image has neither R, G, B nor Y channels (it has: " +
                                 (listed.empty() ? std::string("none") : listed) + ")");
        }
        for (const std::string& name : wanted)
            if (channels.findChannel(name)->xSampling != 1 ||
                channels.findChannel(name)->ySampling != 1)
                throw Error(loc, "EXR channel " + name + " is subsampled (not supported)");
        if (!file.isComplete()) throw Error(loc, "EXR image is truncated (pixels are missing)");
        // Read interleaved (grey: one value per pixel), then copy into the film.
        const int stride = wanted[0] == "Y" ? 1 : 3;
        std::vector<float> values(size_t(w) * h * stride);
        Imf::FrameBuffer frame;
        for (int c = 0; c < stride; ++c)
            frame.insert(wanted[c], Imf::Slice::Make(Imf::FLOAT, values.data() + c, window,
                                                     sizeof(float) * stride));
        file.setFrameBuffer(frame);
        file.readPixels(window.min.y, window.max.y);
        Film film(w, h);
        const float* v = values.data();
        for (int y = 0; y < film.height(); ++y)
            for (int x = 0; x < film.width(); ++x, v += stride)
                film.at(x, y) = stride == 1 ? Color(v[0]) : Color(v[0], v[1], v[2]);
        return film;
    });
}

ExrData read_exr_data(const std::string& path, const std::vector<std::string>& uint_channels) {
    SourceLoc loc{path, 0, 0};
    return with_exr_file(path, [&](Imf::InputFile& file, const Imath::Box2i& window, int w, int h) {
        ExrData data;
        data.width = w;
        data.height = h;
        for (auto it = file.header().begin(); it != file.header().end(); ++it)
            if (const auto* a = dynamic_cast<const Imf::StringAttribute*>(&it.attribute()))
                data.attributes[it.name()] = a->value();
        if (!file.isComplete()) throw Error(loc, "EXR image is truncated (pixels are missing)");
        if (uint_channels.empty()) return data;  // the header only
        Imf::FrameBuffer frame;
        for (const std::string& name : uint_channels) {
            const Imf::Channel* c = file.header().channels().findChannel(name);
            if (!c || c->type != Imf::UINT)
                throw Error(loc, "EXR file has no UINT channel '" + name + "'");
            auto& values = data.uints[name];
            values.resize(size_t(w) * h);
            frame.insert(name, Imf::Slice::Make(Imf::UINT, values.data(), window, sizeof(uint32_t)));
        }
        file.setFrameBuffer(frame);
        file.readPixels(window.min.y, window.max.y);
        return data;
    });
}

}  // namespace lucent
