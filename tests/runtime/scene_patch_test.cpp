#include <doctest/doctest.h>

#include "runtime/engine/scene.h"
#include "runtime/engine/scene_error.h"
#include "runtime/engine/scene_patch.h"

using namespace mgr;

namespace {

// A scene as people write them: comments everywhere, block and flow mappings, a block list.
const std::string kScene = R"(# yaml-language-server: $schema=../schemas/editor.schema.json
mgr: 1
# The head, from the Cranium CT.
nodes:
  ct: {type: image.volume, file: ct.nrrd, window: {center: 40, width: 400}}  # soft tissue
  tf:
    type: transfer.function
    # bone is opaque
    points:
      - [-1000, 0, 0, 0, 0]
      - [500, 1, 0.9, 0.8, 0.5]
  shade:
    type: shader.fragment
    file: "phong.glsl"   # quoted on purpose
    params: {ambient: 0.4, shininess: 24}
output:
  size: [256, 256]
  camera:
    azimuth: 30   # from the left
    elevation: 10
)";

std::string edited(const std::vector<std::string>& edits, bool expectInPlace = true)
{
    bool inPlace = false;
    const std::string text = editedSceneText(kScene, "scene.yaml", edits, &inPlace);
    CHECK(inPlace == expectInPlace);
    return text;
}

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

}  // namespace

TEST_CASE("runtime/engine/scene_patch: an edited value changes in place, comments, order and layout stay")
{
    const std::string text = edited({"output.camera.azimuth=90", "shade.params.ambient=0.25", "ct.window.width=2000"});
    // Exactly three values differ from the file.
    std::string expected = kScene;
    expected.replace(expected.find("azimuth: 30"), 11, "azimuth: 90");
    expected.replace(expected.find("ambient: 0.4"), 12, "ambient: 0.25");
    expected.replace(expected.find("width: 400"), 10, "width: 2000");
    CHECK(text == expected);
}

TEST_CASE("runtime/engine/scene_patch: quoted values, block lists and missing keys are written where they belong")
{
    const std::string text =
        edited({"shade.file=other.glsl", "tf.points=[[-500, 0, 0, 0, 0], [300, 1, 1, 1, 0.8]]", "output.camera.fov=20",
                "shade.params.opacity=0.5", "ct.transform={translate: [1, 2, 3]}", "output.background=[0, 0, 0]"});
    CHECK(has(text, "    file: other.glsl   # quoted on purpose\n"));
    CHECK(has(text, "    points: [[-500, 0, 0, 0, 0], [300, 1, 1, 1, 0.8]]\n  shade:"));
    CHECK(has(text, "    # bone is opaque\n"));
    CHECK(has(text, "  camera:\n    fov: 20\n    azimuth: 30   # from the left\n"));
    CHECK(has(text, "params: {ambient: 0.4, shininess: 24, opacity: 0.5}"));
    CHECK(has(text, "window: {center: 40, width: 400}, transform: {translate: [1, 2, 3]}}  # soft tissue"));
    CHECK(has(text, "output:\n  background: [0, 0, 0]\n  size: [256, 256]\n"));
    CHECK(has(text, "# The head, from the Cranium CT.\n"));
}

TEST_CASE("runtime/engine/scene_patch: what cannot be placed in the text is re-emitted, bad edits are errors")
{
    const std::string anchored = "mgr: 1\nnodes:\n  a: &w {type: transfer.function, points: [[0, 0], [1, 1]]}\n";
    CHECK_FALSE(patchSceneText("mgr: 1\nnodes:\n  a:\n    type: x\n    note: |\n      text\n", "s.yaml", {"a.note=2"}).has_value());
    bool inPlace = true;
    const std::string text = editedSceneText("mgr: 1\nnodes:\n  a:\n    type: x\n    note: |\n      two\n      lines\n", "s.yaml",
                                             {"a.note=one"}, &inPlace);
    CHECK_FALSE(inPlace);  // a block scalar: re-emitted, still right
    CHECK(has(text, "note: one"));
    CHECK(has(editedSceneText(anchored, "s.yaml", {"a.points=[[0, 1], [1, 0]]"}), "[[0, 1], [1, 0]]"));
    CHECK_THROWS_WITH_AS(editedSceneText(kScene, "scene.yaml", {"cta.window.width=1"}), doctest::Contains("no such node"),
                         SceneError);
}
