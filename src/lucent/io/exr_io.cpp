// SPDX-License-Identifier: MIT
// EXR through OpenEXR's C library (OpenEXRCore), opened when an EXR is first read or written
// (core/shared_library.h): linked, OpenEXR's C++ libraries took 2 ms of every start of the
// program. Files are encoded into and decoded from memory, so that the bytes go through the same
// atomic writer as the other formats and every failure names the file.
#include "lucent/io/exr_io.h"

#include <ImfCRgbaFile.h>
#include <openexr.h>

#include <cstring>
#include <fstream>
#include <iterator>
#include <set>

#include "lucent/core/error.h"
#include "lucent/core/memory_budget.h"
#include "lucent/core/parallel.h"
#include "lucent/core/shared_library.h"
#include "lucent/core/zeroed_allocator.h"
#include "lucent/io/file_io.h"

namespace lucent {
namespace {

#define LUCENT_EXR_FUNCTIONS(X) \
    X(exr_start_read) \
    X(exr_start_write) \
    X(exr_finish) \
    X(exr_get_default_error_message) \
    X(exr_get_storage) \
    X(exr_get_data_window) \
    X(exr_get_compression) \
    X(exr_get_channels) \
    X(exr_get_attribute_count) \
    X(exr_get_attribute_by_index) \
    X(exr_get_scanlines_per_chunk) \
    X(exr_get_tile_descriptor) \
    X(exr_read_scanline_chunk_info) \
    X(exr_read_tile_chunk_info) \
    X(exr_decoding_initialize) \
    X(exr_decoding_update) \
    X(exr_decoding_choose_default_routines) \
    X(exr_decoding_run) \
    X(exr_decoding_destroy) \
    X(exr_add_part) \
    X(exr_initialize_required_attr_simple) \
    X(exr_add_channel) \
    X(exr_attr_set_string) \
    X(exr_attr_set_chromaticities) \
    X(exr_write_header) \
    X(exr_write_scanline_chunk_info) \
    X(exr_write_scanline_chunk) \
    X(exr_encoding_initialize) \
    X(exr_encoding_update) \
    X(exr_encoding_choose_default_routines) \
    X(exr_encoding_run) \
    X(exr_encoding_destroy)

LUCENT_LIBRARY_API(ExrApi, exr, LUCENT_EXR_FUNCTIONS,
                   LUCENT_OPENEXR_CORE_SONAME, "libopenexr-3-1-30")

// OpenEXR 3.1's Core cannot decompress DWAA and DWAB (3.2's can), and decodes some B44 and B44A
// files otherwise than the C++ library (32-bit channels, the edges of tiles; exr_io_test finds
// them): the pixels of those four compressions, all made for half floats, are read through the
// C++ library's C interface to RGBA files, as half floats.
#define LUCENT_IMF_RGBA_FUNCTIONS(X) \
    X(ImfOpenInputFile) \
    X(ImfCloseInputFile) \
    X(ImfInputSetFrameBuffer) \
    X(ImfInputReadPixels) \
    X(ImfErrorMessage) \
    X(ImfHalfToFloat)

LUCENT_LIBRARY_API(ImfRgbaApi, imf_rgba, LUCENT_IMF_RGBA_FUNCTIONS,
                   LUCENT_OPENEXR_SONAME, "libopenexr-3-1-30")

// The library reports an error's details through a callback (by default to stderr); the last
// one on this thread is kept for the Error that names the file.
thread_local std::string t_exr_message;

void keep_message(exr_const_context_t, exr_result_t code, const char* msg) {
    t_exr_message = msg && *msg ? msg : exr().exr_get_default_error_message(code);
}

// Throws Error(loc, what + the library's message) unless rv is success; either way the message
// kept is used up, so that none is left for the next call on this thread.
void check(exr_result_t rv, const SourceLoc& loc, const std::string& what) {
    std::string detail;
    detail.swap(t_exr_message);
    if (rv == EXR_ERR_SUCCESS) return;
    if (detail.empty()) detail = exr().exr_get_default_error_message(rv);
    throw Error(loc, what + ": " + detail);
}

// A context that exr_finish closes, whatever happens in between.
struct Context {
    exr_context_t ctx = nullptr;
    Context() = default;
    Context(const Context&) = delete;
    Context& operator=(const Context&) = delete;
    ~Context() {
        if (ctx) exr().exr_finish(&ctx);
    }
};

// A file's bytes, read whole, that the library reads through read_fn.
struct MemoryFile {
    const std::string* bytes;
};

int64_t read_memory(exr_const_context_t, void* user, void* buffer, uint64_t size, uint64_t offset,
                    exr_stream_error_func_ptr_t) {
    const std::string& bytes = *static_cast<MemoryFile*>(user)->bytes;
    if (offset >= bytes.size()) return 0;  // a short read: the library calls it truncated
    uint64_t n = std::min<uint64_t>(size, bytes.size() - offset);
    std::memcpy(buffer, bytes.data() + offset, n);
    return int64_t(n);
}

int64_t memory_size(exr_const_context_t, void* user) {
    return int64_t(static_cast<MemoryFile*>(user)->bytes->size());
}

// The library seeks back to fill in the chunk offset table: writes land at their offsets.
int64_t write_memory(exr_const_context_t, void* user, const void* buffer, uint64_t size,
                     uint64_t offset, exr_stream_error_func_ptr_t) {
    std::string& bytes = *static_cast<std::string*>(user);
    if (offset + size > bytes.size()) bytes.resize(offset + size);
    std::memcpy(bytes.data() + offset, buffer, size);
    return int64_t(size);
}

// The channel names of a layer, in the order of its interleaved values.
std::vector<std::string> channel_names(const ExrLayer& layer) {
    std::string prefix = layer.name.empty() ? "" : layer.name + ".";
    if (layer.channels == 1) return {prefix + "Y"};
    return {prefix + "R", prefix + "G", prefix + "B"};
}

// Same limit as the renderer's: 2^28 pixels of three floats are 3 GiB.
constexpr int64_t kMaxPixels = int64_t(1) << 28;

// Where a chunk's values go: for each of the file's channels (by name) the first value of
// the image's row 0, column 0, and the strides in bytes; channels not wanted are skipped.
struct Destination {
    std::string name;
    uint8_t* base;
    int pixel_stride, line_stride;
    exr_pixel_type_t type;
};

// Sets a pipeline channel's strides and type from the destination of its name, and returns
// the address of that destination's pixel (x, y), or null where no destination has the name.
uint8_t* channel_target(exr_coding_channel_info_t& ch, const std::vector<Destination>& at, int x,
                        int y) {
    for (const Destination& d : at)
        if (d.name == ch.channel_name) {
            ch.user_pixel_stride = d.pixel_stride;
            ch.user_line_stride = d.line_stride;
            ch.user_data_type = uint16_t(d.type);
            ch.user_bytes_per_element = d.type == EXR_PIXEL_HALF ? 2 : 4;
            return d.base + int64_t(y) * d.line_stride + int64_t(x) * d.pixel_stride;
        }
    return nullptr;
}

// The library's two pipelines, started and destroyed through the same calls.
exr_result_t start_pipeline(exr_const_context_t ctx, int part, const exr_chunk_info_t& chunk,
                            bool again, exr_decode_pipeline_t* p) {
    return again ? exr().exr_decoding_update(ctx, part, &chunk, p)
                 : exr().exr_decoding_initialize(ctx, part, &chunk, p);
}
exr_result_t start_pipeline(exr_const_context_t ctx, int part, const exr_chunk_info_t& chunk,
                            bool again, exr_encode_pipeline_t* p) {
    return again ? exr().exr_encoding_update(ctx, part, &chunk, p)
                 : exr().exr_encoding_initialize(ctx, part, &chunk, p);
}
void destroy_pipeline(exr_const_context_t ctx, exr_decode_pipeline_t* p) {
    exr().exr_decoding_destroy(ctx, p);
}
void destroy_pipeline(exr_const_context_t ctx, exr_encode_pipeline_t* p) {
    exr().exr_encoding_destroy(ctx, p);
}

// One thread's decoding or encoding pipeline (the library lets pipelines share a context),
// set up for its first chunk and updated for the next, destroyed with the thread's work.
template <typename Pipe>
struct Pipeline {
    Pipe pipe{};  // EXR_DECODE_PIPELINE_INITIALIZER and its encoding twin: all zero
    exr_const_context_t ctx = nullptr;
    Pipeline() = default;
    Pipeline(const Pipeline&) = delete;
    Pipeline& operator=(const Pipeline&) = delete;
    ~Pipeline() {
        if (ctx) destroy_pipeline(ctx, &pipe);
    }
    exr_result_t start(exr_const_context_t context, int part, const exr_chunk_info_t& chunk) {
        exr_result_t rv = start_pipeline(context, part, chunk, ctx != nullptr, &pipe);
        ctx = context;
        return rv;
    }
};

// An open EXR file read from memory: its first part, which must be flat (not deep).
class ExrReader {
public:
    ExrReader(const std::string& path, const std::string& bytes)
        : m_loc{path, 0, 0}, m_file{&bytes} {
        const ExrApi& api = exr();
        exr_context_initializer_t init = EXR_DEFAULT_CONTEXT_INITIALIZER;
        init.error_handler_fn = &keep_message;
        init.user_data = &m_file;
        init.read_fn = &read_memory;
        init.size_fn = &memory_size;
        // A damaged offset table is an error, not rebuilt from what the chunks say.
        init.flags = EXR_CONTEXT_FLAG_DISABLE_CHUNK_RECONSTRUCTION;
        t_exr_message.clear();
        check(api.exr_start_read(&m_context.ctx, path.c_str(), &init), m_loc,
              "not a valid EXR image");
        check(api.exr_get_storage(m_context.ctx, 0, &m_storage), m_loc, "not a valid EXR image");
        if (m_storage != EXR_STORAGE_SCANLINE && m_storage != EXR_STORAGE_TILED)
            throw Error(m_loc, "EXR image is deep (several samples a pixel): not supported");
        check(api.exr_get_data_window(m_context.ctx, 0, &m_window), m_loc,
              "not a valid EXR image");
        const int64_t w = int64_t(m_window.max.x) - m_window.min.x + 1;
        const int64_t h = int64_t(m_window.max.y) - m_window.min.y + 1;
        if (w <= 0 || h <= 0 || w * h > kMaxPixels)
            throw Error(m_loc, "EXR image of " + std::to_string(w) + " x " + std::to_string(h) +
                                   " pixels is empty or too large (at most 2^28 pixels)");
        m_width = int(w);
        m_height = int(h);
        check(api.exr_get_channels(m_context.ctx, 0, &m_channels), m_loc,
              "not a valid EXR image");
        exr_compression_t compression = EXR_COMPRESSION_NONE;
        check(api.exr_get_compression(m_context.ctx, 0, &compression), m_loc,
              "not a valid EXR image");
        m_half_rgba = compression == EXR_COMPRESSION_B44 || compression == EXR_COMPRESSION_B44A ||
                      compression == EXR_COMPRESSION_DWAA || compression == EXR_COMPRESSION_DWAB;
        collect_chunks();
    }

    const SourceLoc& loc() const { return m_loc; }
    int width() const { return m_width; }
    int height() const { return m_height; }

    // The file's channel of that name, or null.
    const exr_attr_chlist_entry_t* channel(const std::string& name) const {
        for (int i = 0; i < m_channels->num_channels; ++i) {
            const exr_attr_chlist_entry_t& c = m_channels->entries[i];
            if (name == std::string(c.name.str, size_t(c.name.length))) return &c;
        }
        return nullptr;
    }

    std::string channel_list() const {
        std::string listed;
        for (int i = 0; i < m_channels->num_channels; ++i)
            listed += std::string(listed.empty() ? "" : ", ") +
                      std::string(m_channels->entries[i].name.str,
                                  size_t(m_channels->entries[i].name.length));
        return listed.empty() ? std::string("none") : listed;
    }

    std::map<std::string, std::string> string_attributes() const {
        const ExrApi& api = exr();
        std::map<std::string, std::string> out;
        int32_t count = 0;
        check(api.exr_get_attribute_count(m_context.ctx, 0, &count), m_loc, "not a valid EXR image");
        for (int32_t i = 0; i < count; ++i) {
            const exr_attribute_t* a = nullptr;
            check(api.exr_get_attribute_by_index(m_context.ctx, 0, EXR_ATTR_LIST_FILE_ORDER, i, &a),
                  m_loc, "not a valid EXR image");
            if (a && a->type == EXR_ATTR_STRING && a->string)
                out[a->name] = std::string(a->string->str ? a->string->str : "",
                                           size_t(std::max(0, a->string->length)));
        }
        return out;
    }

    // Decodes every chunk of level 0 into the destinations, converted to their types.
    void read(const std::vector<Destination>& to) const {
        if (to.empty()) return;
        if (m_half_rgba) return read_rgba(to);
        const ExrApi& api = exr();
        // Decoded on all cores, each thread with a pipeline of its own (read_memory only reads).
        const int threads = hardware_threads();
        std::vector<Pipeline<exr_decode_pipeline_t>> pipelines(static_cast<size_t>(threads));
        parallel_for(int(m_pieces.size()), threads, [&](int k, int thread) {
            auto& p = pipelines[size_t(thread)];
            const Piece& piece = m_pieces[size_t(k)];
            check(p.start(m_context.ctx, 0, piece.chunk), m_loc, "EXR image is damaged");
            for (int c = 0; c < p.pipe.channel_count; ++c)
                p.pipe.channels[c].decode_to_ptr =
                    channel_target(p.pipe.channels[c], to, piece.x, piece.y);
            check(api.exr_decoding_choose_default_routines(m_context.ctx, 0, &p.pipe), m_loc,
                  "EXR image cannot be decoded");
            check(api.exr_decoding_run(m_context.ctx, 0, &p.pipe), m_loc,
                  "EXR image is damaged or truncated");
        });
    }

private:
    // The chunks of level 0, each with its top-left pixel, checked to lie in the file before
    // any pixel is allocated: a few bytes may not claim a huge image.
    void collect_chunks() {
        const ExrApi& api = exr();
        if (m_storage == EXR_STORAGE_SCANLINE) {
            int32_t lines = 0;
            check(api.exr_get_scanlines_per_chunk(m_context.ctx, 0, &lines), m_loc,
                  "not a valid EXR image");
            if (lines <= 0) throw Error(m_loc, "not a valid EXR image: no scanlines a chunk");
            for (int y = 0; y < m_height;) {
                Piece piece{};
                check(api.exr_read_scanline_chunk_info(m_context.ctx, 0, m_window.min.y + y,
                                                       &piece.chunk),
                      m_loc, "EXR image is damaged or truncated");
                // A chunk starts at a multiple of its lines from the window's top.
                const int top = piece.chunk.start_y - m_window.min.y;
                if (top > y || piece.chunk.height <= 0 || top + piece.chunk.height <= y)
                    throw Error(m_loc, "EXR image is damaged: scanline " + std::to_string(y) +
                                           " is in no chunk");
                piece.y = top;
                m_pieces.push_back(piece);
                y = top + piece.chunk.height;
            }
        } else {
            uint32_t tile_w = 0, tile_h = 0;
            exr_tile_level_mode_t levels;
            exr_tile_round_mode_t rounding;
            check(api.exr_get_tile_descriptor(m_context.ctx, 0, &tile_w, &tile_h, &levels,
                                              &rounding),
                  m_loc, "not a valid EXR image");
            if (tile_w == 0 || tile_h == 0)
                throw Error(m_loc, "not a valid EXR image: empty tiles");
            const int tiles_x = int((uint32_t(m_width) + tile_w - 1) / tile_w);
            const int tiles_y = int((uint32_t(m_height) + tile_h - 1) / tile_h);
            for (int ty = 0; ty < tiles_y; ++ty)
                for (int tx = 0; tx < tiles_x; ++tx) {
                    Piece piece{};
                    check(api.exr_read_tile_chunk_info(m_context.ctx, 0, tx, ty, 0, 0,
                                                       &piece.chunk),
                          m_loc, "EXR image is damaged or truncated");
                    piece.x = tx * int(tile_w);
                    piece.y = ty * int(tile_h);
                    if (piece.chunk.width <= 0 || piece.chunk.height <= 0 ||
                        piece.x + piece.chunk.width > m_width ||
                        piece.y + piece.chunk.height > m_height)
                        throw Error(m_loc, "EXR image is damaged: a tile lies outside the image");
                    m_pieces.push_back(piece);
                }
        }
        for (const Piece& piece : m_pieces)
            if (piece.chunk.data_offset > m_file.bytes->size() ||
                piece.chunk.packed_size > m_file.bytes->size() - piece.chunk.data_offset)
                throw Error(m_loc, "EXR image is truncated (pixels are missing)");
    }

    // A B44 or DWA file's R, G, B (or Y) through OpenEXR's RGBA interface, which reads them as
    // half floats (a Y image gives its Y as R, G and B): exact for half channels, which these
    // compressions are made for; 32-bit channels come back rounded to half.
    void read_rgba(const std::vector<Destination>& to) const {
        check_attribute_sizes();
        const ImfRgbaApi& api = imf_rgba();
        std::vector<ImfRgba, ZeroedAllocator<ImfRgba>> pixels(size_t(m_width) * m_height);
        ImfInputFile* in = api.ImfOpenInputFile(m_loc.file.c_str());
        if (!in) throw Error(m_loc, std::string("not a valid EXR image: ") + api.ImfErrorMessage());
        // Strides in pixels; the base is that of the data window's (0, 0), which may lie outside
        // the buffer, so it is computed as an integer (the library adds the window back).
        const int64_t origin = int64_t(m_window.min.x) + int64_t(m_window.min.y) * m_width;
        auto* base = reinterpret_cast<ImfRgba*>(reinterpret_cast<uintptr_t>(pixels.data()) -
                                                uintptr_t(origin) * sizeof(ImfRgba));
        bool ok = api.ImfInputSetFrameBuffer(in, base, 1, size_t(m_width)) &&
                  api.ImfInputReadPixels(in, m_window.min.y, m_window.max.y);
        std::string message = ok ? "" : api.ImfErrorMessage();
        api.ImfCloseInputFile(in);
        if (!ok) throw Error(m_loc, "EXR image is damaged or truncated: " + message);
        for (const Destination& d : to) {
            const ImfHalf ImfRgba::*value = d.name == "R" || d.name == "Y" ? &ImfRgba::r
                                          : d.name == "G"                  ? &ImfRgba::g
                                          : d.name == "B"                  ? &ImfRgba::b
                                                                           : nullptr;
            if (!value || d.type != EXR_PIXEL_FLOAT)
                throw Error(m_loc, "channel '" + d.name + "' of a B44- or DWA-compressed EXR "
                                   "image cannot be read (only R, G, B and Y)");
            const ImfRgba* p = pixels.data();
            for (int y = 0; y < m_height; ++y)
                for (int x = 0; x < m_width; ++x, ++p) {
                    float v = api.ImfHalfToFloat(p->*value);
                    std::memcpy(d.base + int64_t(y) * d.line_stride + int64_t(x) * d.pixel_stride,
                                &v, sizeof v);
                }
        }
    }

    // OpenEXR 3.1's C++ library allocates what a header's attribute says its value takes before
    // reading it (a 524-byte file made it take 1.9 GB; the C library skips such a value): each
    // attribute of each header must fit in the file before that library sees it.
    void check_attribute_sizes() const {
        const std::string& b = *m_file.bytes;
        size_t pos = 8;  // after the magic number and the version
        auto word = [&](const char* what) {
            size_t end = b.find('\0', pos);
            if (end == std::string::npos || end - pos > 255)
                throw Error(m_loc, std::string("not a valid EXR image: its header has a bad ") +
                                       what);
            std::string w = b.substr(pos, end - pos);
            pos = end + 1;
            return w;
        };
        const bool multipart = b.size() >= 8 && (uint8_t(b[5]) & 0x10) != 0;  // version bit 12
        while (true) {
            while (true) {  // one header: attributes up to an empty name
                const std::string name = word("attribute name");
                if (name.empty()) break;
                word("attribute type");
                int32_t size = -1;
                if (pos + 4 <= b.size()) std::memcpy(&size, b.data() + pos, 4);
                pos += 4;
                if (size < 0 || pos > b.size() || size_t(size) > b.size() - pos)
                    throw Error(m_loc, "not a valid EXR image: its attribute '" + name +
                                           "' claims more bytes than the file holds");
                pos += size_t(size);
            }
            // A multi-part file's headers end with an empty one.
            if (!multipart || pos >= b.size() || b[pos] == '\0') break;
        }
    }

    SourceLoc m_loc;
    MemoryFile m_file;
    Context m_context;
    exr_storage_t m_storage = EXR_STORAGE_SCANLINE;
    exr_attr_box2i_t m_window{};
    int m_width = 0, m_height = 0;
    const exr_attr_chlist_t* m_channels = nullptr;
    bool m_half_rgba = false;  ///< B44, B44A, DWAA or DWAB: read_rgba reads the pixels.
    // A chunk, with its top-left pixel from the data window's corner.
    struct Piece {
        exr_chunk_info_t chunk;
        int x, y;
    };
    std::vector<Piece> m_pieces;
};

// Reads the EXR file at path whole and calls body(reader); any failure names the path.
template <typename Body>
auto with_exr_file(const std::string& path, Body&& body) {
    SourceLoc loc{path, 0, 0};
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(loc, "cannot open image");
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (in.bad()) throw Error(loc, "read error");
    ExrReader reader(path, bytes);
    return body(reader);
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
    std::vector<Destination> from;  // the values of each channel, as the encoder reads them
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
        const int x_stride = int(sizeof(float)) * layer.channels;
        for (size_t c = 0; c < names.size(); ++c) {
            // The library only reads through the pointer; the cast is its API's.
            auto* base = reinterpret_cast<uint8_t*>(const_cast<float*>(layer.pixels.data() + c));
            from.push_back({names[c], base, x_stride, x_stride * width, EXR_PIXEL_FLOAT});
        }
    }
    for (const ExrUintChannel& channel : uints) {
        if (channel.values.size() != pixel_count)
            throw Error(loc, "channel '" + channel.name + "' has " +
                                 std::to_string(channel.values.size()) + " values, not " +
                                 std::to_string(pixel_count));
        if (!seen.insert(channel.name).second)
            throw Error(loc, "channel '" + channel.name + "' is given twice");
        auto* base = reinterpret_cast<uint8_t*>(const_cast<uint32_t*>(channel.values.data()));
        from.push_back({channel.name, base, int(sizeof(uint32_t)),
                        int(sizeof(uint32_t)) * width, EXR_PIXEL_UINT});
    }

    const ExrApi& api = exr();
    std::string bytes;
    {
        exr_context_initializer_t init = EXR_DEFAULT_CONTEXT_INITIALIZER;
        init.error_handler_fn = &keep_message;
        init.user_data = &bytes;
        init.write_fn = &write_memory;
        const std::string what = "cannot encode EXR image";
        t_exr_message.clear();
        Context context;
        check(api.exr_start_write(&context.ctx, path.c_str(), EXR_WRITE_FILE_DIRECTLY, &init),
              loc, what);
        exr_context_t ctx = context.ctx;
        int part = 0;
        check(api.exr_add_part(ctx, nullptr, EXR_STORAGE_SCANLINE, &part), loc, what);
        check(api.exr_initialize_required_attr_simple(ctx, part, width, height,
                                                       EXR_COMPRESSION_ZIP),
              loc, what);
        for (const Destination& d : from)
            check(api.exr_add_channel(ctx, part, d.name.c_str(), d.type, EXR_PERCEPTUALLY_LINEAR,
                                      1, 1),
                  loc, what + " (channel '" + d.name + "')");
        // The colour space of the values: linear Rec. 709 / sRGB primaries with a D65 white,
        // so that readers need not guess.
        const exr_attr_chromaticities_t rec709{0.64f, 0.33f, 0.30f, 0.60f,
                                               0.15f, 0.06f, 0.3127f, 0.3290f};
        check(api.exr_attr_set_chromaticities(ctx, part, "chromaticities", &rec709), loc, what);
        for (const auto& [name, value] : attributes)
            check(api.exr_attr_set_string(ctx, part, name.c_str(), value.c_str()), loc,
                  what + " (attribute '" + name + "')");
        check(api.exr_write_header(ctx), loc, what);
        int32_t lines = 0;
        check(api.exr_get_scanlines_per_chunk(ctx, part, &lines), loc, what);
        if (lines <= 0) throw Error(loc, what + ": no scanlines a chunk");
        const int chunks = (height + lines - 1) / lines;
        std::vector<exr_chunk_info_t> chunk(static_cast<size_t>(chunks));
        for (int k = 0; k < chunks; ++k)
            check(api.exr_write_scanline_chunk_info(ctx, part, k * lines, &chunk[size_t(k)]), loc,
                  what);
        // The chunks are compressed on all cores (zlib is most of the time: 0.2 s for a
        // 1024 x 1024 image on one), each thread with its own pipeline, into buffers of their own
        // rather than written; then they are written in order.
        std::vector<std::string> packed(static_cast<size_t>(chunks));
        const int threads = hardware_threads();
        std::vector<Pipeline<exr_encode_pipeline_t>> pipelines(static_cast<size_t>(threads));
        parallel_for(chunks, threads, [&](int k, int thread) {
            auto& p = pipelines[size_t(thread)];
            check(p.start(ctx, part, chunk[size_t(k)]), loc, what);
            for (int c = 0; c < p.pipe.channel_count; ++c)  // every channel is one of `from`
                p.pipe.channels[c].encode_from_ptr =
                    channel_target(p.pipe.channels[c], from, 0, k * lines);
            check(api.exr_encoding_choose_default_routines(ctx, part, &p.pipe), loc, what);
            // Kept, not written: the chunks are written in order below.
            p.pipe.yield_until_ready_fn = nullptr;
            p.pipe.encoding_user_data = &packed[size_t(k)];
            p.pipe.write_fn = [](exr_encode_pipeline_t* e) -> exr_result_t {
                static_cast<std::string*>(e->encoding_user_data)
                    ->assign(static_cast<const char*>(e->compressed_buffer), e->compressed_bytes);
                return EXR_ERR_SUCCESS;
            };
            check(api.exr_encoding_run(ctx, part, &p.pipe), loc, what);
        });
        pipelines.clear();  // destroyed while their context is open
        for (int k = 0; k < chunks; ++k)
            check(api.exr_write_scanline_chunk(ctx, part, k * lines, packed[size_t(k)].data(),
                                               packed[size_t(k)].size()),
                  loc, what);
        // Finishing writes the chunk offset table into the bytes.
        exr_result_t finished = api.exr_finish(&context.ctx);
        context.ctx = nullptr;
        check(finished, loc, what);
    }
    write_file_atomically(path, bytes);
}

Film read_exr(const std::string& path) {
    return with_exr_file(path, [&](const ExrReader& file) {
        const SourceLoc& loc = file.loc();
        std::vector<std::string> wanted;
        if (file.channel("R") && file.channel("G") && file.channel("B")) {
            wanted = {"R", "G", "B"};
        } else if (file.channel("Y")) {
            wanted = {"Y"};
        } else {
            throw Error(loc, "EXR image has neither R, G, B nor Y channels (it has: " +
                                 file.channel_list() + ")");
        }
        for (const std::string& name : wanted)
            if (file.channel(name)->x_sampling != 1 || file.channel(name)->y_sampling != 1)
                throw Error(loc, "EXR channel " + name + " is subsampled (not supported)");
        // Read interleaved (grey: one value per pixel), then copy into the film.
        const int w = file.width(), h = file.height();
        const int stride = int(wanted.size());
        check_memory(loc, "EXR image of " + std::to_string(w) + " x " + std::to_string(h) +
                              " pixels", uint64_t(w) * h * (sizeof(float) * stride + sizeof(Color)));
        // Zero from the kernel, not written here: a damaged file that claims a large image
        // costs no more than the pixels decoded before its error.
        std::vector<float, ZeroedAllocator<float>> values(size_t(w) * h * stride);
        std::vector<Destination> to;
        for (int c = 0; c < stride; ++c)
            to.push_back({wanted[c], reinterpret_cast<uint8_t*>(values.data() + c),
                          int(sizeof(float)) * stride, int(sizeof(float)) * stride * w,
                          EXR_PIXEL_FLOAT});
        file.read(to);
        Film film(w, h);
        const float* v = values.data();
        for (int y = 0; y < film.height(); ++y)
            for (int x = 0; x < film.width(); ++x, v += stride)
                film.at(x, y) = stride == 1 ? Color(v[0]) : Color(v[0], v[1], v[2]);
        return film;
    });
}

ExrData read_exr_data(const std::string& path, const std::vector<std::string>& uint_channels) {
    return with_exr_file(path, [&](const ExrReader& file) {
        ExrData data;
        data.width = file.width();
        data.height = file.height();
        data.attributes = file.string_attributes();
        std::vector<Destination> to;
        check_memory(file.loc(), "EXR channels of " + std::to_string(data.width) + " x " +
                                     std::to_string(data.height) + " pixels",
                     uint64_t(data.width) * data.height * sizeof(uint32_t) * uint_channels.size());
        for (const std::string& name : uint_channels) {
            const exr_attr_chlist_entry_t* c = file.channel(name);
            if (!c || c->pixel_type != EXR_PIXEL_UINT || c->x_sampling != 1 ||
                c->y_sampling != 1)
                throw Error(file.loc(), "EXR file has no UINT channel '" + name + "'");
            auto& values = data.uints[name];
            values = ExrUints(size_t(data.width) * data.height);  // made at its size, not written
            to.push_back({name, reinterpret_cast<uint8_t*>(values.data()), int(sizeof(uint32_t)),
                          int(sizeof(uint32_t)) * data.width, EXR_PIXEL_UINT});
        }
        file.read(to);  // with no channel asked for, checks that every chunk is in the file
        return data;
    });
}

}  // namespace lucent
