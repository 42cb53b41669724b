// SPDX-License-Identifier: MIT
// Renders split into parts that any scheduler can run (a Slurm job array, a shell loop), and
// their merge: a part holds the film's exact sums for its tiles or its sample range, never
// colours, so the merged image is the one-process render's, bit for bit.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "lucent/app/tonemap.h"
#include "lucent/render/distribution.h"
#include "lucent/scene/camera.h"

namespace lucent {

/// Which piece of a render a part is: the K-th of N (1-based), by tiles (tile t belongs to
/// part t mod N + 1) or by a range of every pixel's sample indices.
struct PartSpec {
    enum class Split { Tiles, Samples } split = Split::Tiles;
    int index = 1, count = 1;
};

/// Parses "K/N" (1 <= K <= N); false if it is not that.
bool parse_part(const std::string& text, PartSpec* spec);

/// The sample indices [begin, end) of a samples part of a render of spp samples a pixel.
void part_samples(const PartSpec& part, int spp, int* begin, int* end);

/// The state a part's render starts from: pixels outside its tiles, or all pixels at the start
/// of its sample range, with sample_end set.
RenderState part_state(const PartSpec& part, int width, int height, int spp);

/// What a part records besides its sums, in its EXR header.
struct PartHeader {
    PartSpec part;
    std::string scene;        ///< The scene file's path, for messages.
    uint64_t scene_hash = 0;  ///< Of the scene file's bytes.
    std::string options;      ///< Every setting that shapes the image, but spp.
    int spp = 1;              ///< The render's samples a pixel.
    std::string sampler;
    int sample_begin = 0, sample_end = 0;  ///< The samples it took of each pixel (its tiles').
    SensorResponse sensor;    ///< The camera's exposure and vignetting.
    ToneMapSettings tone;     ///< The scene's development.
};

/// Writes the part as an EXR: the developed preview of its sums as R, G, B, the exact sums as
/// UINT channels, and the header as string attributes; atomically.
void write_part(const std::string& path, const SampleFilm& film, const PartHeader& header);

struct MergeArgs {
    std::vector<std::string> parts;
    std::string output;
    bool preview = false;  ///< Merge what is there: samples parts need only start at 0.
    ToneMapArgs tone;
    bool quiet = false;
};

/// `lucent merge PART... -o OUT`: checks that the parts belong together (one scene, one set of
/// options, none repeated, none missing unless --preview) and writes the image. Returns 0, 1
/// for bad or mismatched parts, 2 for usage errors.
int run_merge(const MergeArgs& args);

}  // namespace lucent
