#pragma once
// Exemplar-based solid texture synthesis (the seed's Program 10, L3318-3353, with its speed-ups:
// a pyramid, PCA and k-means), in the manner of Kopf et al. 2007: a periodic S^3 volume whose
// three axis-aligned slices through every voxel look like neighbourhoods of a 2D exemplar.
// Two exemplars blend through an appended category coordinate (L3383-3392, Fig. 82).
// Pure CPU; deterministic for a seed whatever the number of threads.
#include <cstdint>
#include <string>
#include <vector>

#include "runtime/model/texture.h"

namespace mgr {

// A 2D image in [0, 1]: grey (1 channel) or RGB (3), row 0 at the bottom (q grows upward).
struct Exemplar {
    int width = 0;
    int height = 0;
    int channels = 1;
    std::vector<float> values;  // (y * width + x) * channels + c
    float at(int x, int y, int c) const { return values[(static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x)) * static_cast<size_t>(channels) + static_cast<size_t>(c)]; }
};

// Area-averaged to at most `maxSide` pixels on its longer side (aspect kept); as it is if smaller.
Exemplar shrinkExemplar(const Exemplar& e, int maxSide);
// The same image with 3 channels (grey copied), for pairing a grey exemplar with an RGB one.
Exemplar toRgb(const Exemplar& e);

// With two exemplars the category c(p) = smoothstep(from, to, p) in texture coordinates says how
// much of exemplar B a voxel should look like; it is appended to each neighbourhood as
// weight * sqrt(D) * c, so weight 1 separates the categories as far as neighbourhoods that differ
// by 1 in every value.
struct Blend {
    float weight = 1.0f;
    float from = 0.25f;
    float to = 0.75f;
};

// How a voxel's matches move it: toward the mean of its three slices' matched centre pixels
// (Program 10 as the seed writes it), or toward the robustly weighted mean of what every
// matched window covering it says it should be (Kopf et al. 2007). Centre blurs to a flat
// grey on structured exemplars (docs/appearance.md: brick); Patches keeps their structure.
enum class Update { Centre, Patches };

// Whether each iteration ends by giving the solution the exemplar's histogram (Kopf et al. 2007).
enum class Histogram { Match, Keep };

struct SynthesisParams {
    int size = 64;         // texels along each axis of the finest solution
    int kernel = 5;        // N: odd; an N x N neighbourhood per slice
    int levels = 3;        // pyramid levels: the coarsest solution is size / 2^(levels - 1)
    int iterations = 4;    // per level
    int components = 12;   // d: PCA components kept (at most D = N * N * channels)
    int clusters = 64;     // K: k-means clusters of the observations
    int probes = 1;        // clusters searched exhaustively, the nearest centres first
    float step = 1.0f;     // how far a voxel moves toward its matches per iteration, (0, 1]
    Update update = Update::Patches;
    Histogram histogram = Histogram::Match;
    std::uint32_t seed = 1;
    Blend blend;
    Wrap wrap = Wrap::Repeat;  // only recorded in the texture: the volume is periodic in any case
    std::string label = "synthesis";  // for the progress bar
    int threads = 0;                  // workers; 0: one per core (at most 8). The result is the same.
};

struct SynthesisResult {
    Texture3D texture;  // RGBA, alpha 1
    // Per level (coarse to fine), per iteration: the mean squared distance, in PCA space plus
    // the category coordinate, from each voxel's slice neighbourhoods to their nearest exemplar
    // observations, measured on the solution as that iteration found it (before its update).
    std::vector<std::vector<double>> energy;
};

// Throws std::invalid_argument when the parameters are unusable (even kernel, size or levels
// leaving the coarsest solution smaller than the kernel, ...).
void checkSynthesisParams(const SynthesisParams& p);
// Throws std::invalid_argument when the exemplar, or its coarsest pyramid level, is smaller than
// the kernel. The message says its size, not its name: the caller knows the name.
void checkExemplar(const Exemplar& e, const SynthesisParams& p);

// One exemplar, or two (A at category 0, B at 1) of the same channel count.
SynthesisResult synthesize(const std::vector<Exemplar>& exemplars, const SynthesisParams& p);

}  // namespace mgr
