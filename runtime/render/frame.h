#pragma once
// Rendered pictures and what renders them. A compositor evaluates to a FrameSource (its
// program and textures, made once); each frame is then a call with a camera, not a new
// evaluation.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "runtime/render/camera.h"

namespace mgr {

struct Frame {
    glm::ivec2 size{0};
    std::vector<float> rgba;   // premultiplied over the background, top row first
    std::vector<float> depth;  // [0, 1] window depth, 1 where nothing was hit, top row first
};

struct FrameRequest {
    glm::ivec2 size{512, 512};
    Camera camera;
    glm::vec4 background{0, 0, 0, 1};
    double time = 0.0;  // the global animation time, [0, 1]
    // Interactive quality (the viewer while the user drags): sample `stepScale` times more
    // coarsely, and with `draft` use only what is built; without it, a source first builds what
    // it deferred (acceleration structures), so a final frame is always complete.
    float stepScale = 1.0f;
    bool draft = false;
};

// What dragging in a view moves: a scene parameter (a slice's position, mm), and how many mm a
// pixel of vertical drag is. Slice views offer one; other views none.
struct SliceDrag {
    std::string key;      // "node.param", as the viewer's panels edit it
    double value = 0;     // its value now
    double mmPerPixel = 1;
};

class FrameSource : public PortValue {
public:
    static constexpr PortType kType{"frame"};
    PortType type() const override { return kType; }
    virtual Frame render(const FrameRequest& request) const = 0;
    virtual Bounds bounds() const = 0;  // what the default camera frames
    // True while deferred work remains, which the next frame without `draft` does.
    virtual bool deferred() const { return false; }
    // The world point (mm) a pixel (x right, y down from the top-left, pixel centres at +0.5)
    // of a frame of `size` shows, where that is one point (a slice view); else nullopt.
    virtual std::optional<glm::dvec3> worldAt(glm::dvec2 /*pixel*/, glm::ivec2 /*size*/) const { return std::nullopt; }
    // What a drag at the pixel moves, where the view has a plane to move; else nullopt.
    virtual std::optional<SliceDrag> sliceAt(glm::dvec2 /*pixel*/, glm::ivec2 /*size*/) const { return std::nullopt; }
};

// PNG (8-bit, clamped) or EXR (float RGBA) by extension, through a temporary file and a
// rename: a failed write leaves nothing.
void writeFrame(const Frame& frame, const std::filesystem::path& file);

namespace gl {
class Framebuffer;
}
// A framebuffer's colour and depth as a frame (read back, top row first).
Frame frameFrom(const gl::Framebuffer& target);

// GL reads bottom row first; frames are top row first.
std::vector<float> flipRows(const std::vector<float>& pixels, glm::ivec2 size, int channels);

}  // namespace mgr
