#pragma once
#include <optional>
#include <string>
#include <vector>

#include "tools/cli/session.h"

namespace mgr::cli {

struct RenderOptions {
    std::string output;  // -o
    std::string size;    // --size WxH
    std::string frames;  // --frames A:B:STEP: an orbit
    std::string time;    // --time T, or A:B:STEP: a sweep with the camera fixed
    double fps = 25;     // --fps: of a video (-o NAME.mp4, .webm, .mkv, .gif)
    std::string view;    // --view ID: the compositor; default output.view or the last one
    bool window = false; // --window: also show each frame in a GLFW window
    std::string camera;  // --camera NAME: a camera of output.cameras
    std::string path;    // --path NAME: the frames of a camera path of output.paths
};

int renderCommand(const SceneOptions& scene, const RenderOptions& options);

struct BenchOptions {
    int frames = 60;
    std::string size;  // WxH; default the scene's output.size
    std::string view;
    bool json = false;
    std::string save;  // write frame 0 here, for quality comparisons
    double time = -1;  // --time T for every frame; below 0: going 0 -> 1 with the orbit (a dynamic scene)
    std::string path;  // --path NAME: the frames along a camera path instead of the orbit
};
// Evaluates the scene (timed), then renders an orbit of `frames` frames and reports fps.
int benchCommand(const SceneOptions& scene, const BenchOptions& options);
int glslCommand(const SceneOptions& scene, const std::string& node);
// Writes schemas/fragments/<name>.schema.json for every shaders/fragments/*.glsl.
int fragmentSchemasCommand(const std::string& dir);
// SSIM, mean error and differing pixels of two images.
// The editor schema (runtime/engine/editor_schema.h) to stdout, or to `output`.
int schemaCommand(const std::string& output);

// Prints SSIM, mean error and differing pixels; 1 when `minSsim` is given and the SSIM is below it.
int compareCommand(const std::string& a, const std::string& b, std::optional<double> minSsim = std::nullopt);

}  // namespace mgr::cli
