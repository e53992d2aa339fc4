#pragma once
// GL test helpers: run one fragment on given values, render a scene's compositor. Real GL
// (EGL, llvmpipe here), never mocked.
#include <map>
#include <optional>
#include <variant>

#include "runtime/glsl/fragment_value.h"
#include "runtime/render/frame.h"
#include "tests/support/harness.h"

namespace mgr::test {

using ProbeValue = std::variant<float, glm::vec3, glm::vec4, PortValuePtr>;

struct ProbeCase {
    std::map<std::string, ProbeValue> inputs;  // by input name; data inputs take a PortValuePtr
    glm::vec3 position{0.0f};
    glm::vec3 direction{0.0f, 0.0f, 1.0f};
    glm::vec4 accumulated{0.0f};
    float step = 1.0f;
    // Surface builtins.
    glm::vec3 normal{0.0f, 0.0f, -1.0f};
    float facing = 1.0f;
    glm::vec3 uvt{0.0f};
    glm::vec3 split{0.0f, 0.0f, 0.5f};  // the split coordinates of uvt, as the surface's vertices would give them
    glm::vec3 medial{0.0f};
    float time = 0.0f;
    std::optional<glm::vec3> unwarped;  // unset: the position
};

// The fragment `name` (shaders/fragments/<name>.glsl) with `params` (header defaults for the
// rest) on one case; the output `output` (default: the first), padded to a vec4.
glm::vec4 runFragment(const std::string& name, const Json& params, const ProbeCase& probe, const std::string& output = "");

// A fragment a node built (shader.rules, shader.photo: generated GLSL), its output `output`, on
// one case; its inputs are what the node wired (the probe's builtins where they are builtins).
glm::vec4 runFragmentValue(const std::shared_ptr<const FragmentValue>& fragment, const std::string& output, const ProbeCase& probe);

// STYLE.md's shorthand: a fragment with one float input and a float output, on several values.
std::vector<float> runFragment(const std::string& name, const std::map<std::string, float>& params,
                               const std::vector<float>& values);

// Evaluates the scene's compositor `view` and renders one frame.
Frame renderView(SceneFixture& scene, const std::string& view, const FrameRequest& request);

// Mean and standard deviation of a frame's luminance: a blank or constant image has ~0 spread.
struct ImageStats {
    double mean = 0, spread = 0;
    double covered = 0;  // fraction of pixels that differ from the corner pixel (the background)
};
ImageStats imageStats(const Frame& frame);

}  // namespace mgr::test
