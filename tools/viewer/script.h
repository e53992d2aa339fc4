#pragma once
// `mgr view --script FILE`: timed actions that drive the viewer as a user would, for tests and
// benchmarks. A script is a YAML list; each action is a mapping with one of the keys below and
// may wait first (`after: SECONDS`).
//
//   - frames: N                 draw N more frames
//   - idle: true                wait until no reload runs and the picture is final
//   - set: {node.key: value}    edit parameters as the panels do
//   - write: {file: F, text: T} write a file (relative to the script), in place; {from: G}
//                               instead of text copies G's contents
//   - replace: {file: F, text: T} write a new file and rename it over F, as many editors save
//   - camera: {azimuth: A, elevation: E, distance: D, fov: F}
//   - view: A|P|L|R|S|I          the camera panel's buttons: anterior ... inferior
//   - layout: NAME               the camera panel's layouts: scene, four_up, axial, coronal, sagittal
//   - drag: {frames: N, azimuth: DEG}   orbit with the mouse held: draft frames; prints fps
//   - slice_drag: {x: X, y: Y, pixels: P}   drag P pixels up at (X, Y), fractions of the window:
//                               in a slice view, its plane moves as a mouse drag moves it
//   - flashlight: {dx: PX, dy: PX, wheel: STEPS}   Ctrl + drag and Ctrl + wheel: the scene's
//                               first shape.flashlight moves in the view plane and scales
//   - screenshot: OUT.png       the picture at full quality (relative to the script)
//   - capture: OUT.png          the window as shown, panels included
//   - save: OUT.yaml            write the scene with the edits to a new file
//   - expect: {error: true|false, contains: TEXT}   exit 1 unless the error overlay agrees
//   - stats: LABEL              print "stats LABEL rss_kib=.. gl_objects=.. uploads=.. programs=.."
//   - quit: true
#include <filesystem>
#include <string>
#include <vector>

#include "runtime/engine/yaml_json.h"

namespace mgr::viewer {

struct Action {
    std::string kind;     // one of the keys above
    double after = 0.0;   // seconds to wait before it
    Json args;
    int line = 0;         // in the script, for messages
};

// Throws SceneError (file:line) for malformed scripts.
std::vector<Action> loadScript(const std::filesystem::path& file);

}  // namespace mgr::viewer
