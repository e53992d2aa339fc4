#include "tools/viewer/viewer.h"

#include <epoxy/gl.h>  // before GLFW, which must not include GL itself
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <map>
#include <iostream>

#include <unistd.h>

#include "runtime/base/limits.h"
#include "runtime/engine/disk_cache.h"
#include "runtime/gl/context.h"
#include "runtime/render/gpu_context.h"
#include "runtime/gl/objects.h"
#include "runtime/glsl/program_builder.h"
#include "runtime/live/controls.h"
#include "runtime/live/live_scene.h"
#include "runtime/live/watcher.h"
#include "runtime/base/paths.h"
#include "runtime/render/output.h"
#include "runtime/base/text.h"
#include "tools/viewer/layouts.h"
#include "tools/viewer/panels.h"
#include "tools/viewer/script.h"

namespace mgr::viewer {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

constexpr float kPanelWidth = 360.0f;  // window pixels; at most 60 % of a narrow window

double msSince(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

glm::ivec2 parseWindowSize(const std::string& text)
{
    int w = 0, h = 0;
    if (std::sscanf(text.c_str(), "%dx%d", &w, &h) != 2 || w < 64 || h < 64 || w > 8192 || h > 8192)
        throw SceneError({"command line", 0, 0}, "", "--size", "expected WxH between 64x64 and 8192x8192, got '" + text + "'");
    return {w, h};
}

const char* kHelp =
    "Mouse: left drag orbits, right drag (or shift + left) pans, wheel zooms.\n"
    "  Ctrl + left drag moves the scene's flashlight in the view plane, Ctrl + wheel scales it.\n"
    "Keys:\n"
    "  ?, F1      this help\n"
    "  Tab        show or hide the panels\n"
    "  R          reset the camera to the scene's\n"
    "  L          next layout: the scene's view, four-up, axial, coronal, sagittal\n"
    "  arrows     orbit by 5 degrees\n"
    "  + / -      zoom\n"
    "  Space      play or pause the time\n"
    "  S, F12     screenshot (mgr-view-NNNN.png in the current folder)\n"
    "  F5         reload now\n"
    "  Ctrl+S     save the panels' edits into the scene (asks first)\n"
    "  Esc, Q     quit";

class Viewer {
public:
    Viewer(const cli::SceneOptions& scene, const ViewOptions& options)
        : options_(options), live_(liveOptions(scene, options))
    {
    }

    int run();

private:
    static LiveOptions liveOptions(const cli::SceneOptions& s, const ViewOptions& o)
    {
        LiveOptions l{fs::path(s.scene), s.overrides, std::nullopt, o.view, makeLayout};
        if (!s.noCache) l.cacheDir = s.cacheDir.empty() ? defaultCacheDir() : fs::path(s.cacheDir);
        return l;
    }

    void startUi();
    void stopUi();
    void pollFiles();
    void pollScene();
    bool interacting() const;
    void handleMouse();
    bool dragSlice(glm::dvec2 pixel, double upward);  // false: no slice there
    bool moveFlashlight(glm::dvec2 pixels, double wheel);  // false: the scene has none
    bool standardView(const std::string& side);  // A, P, L, R, S, I; false for another
    void orbitCamera();                          // a posed camera becomes the orbit the mouse moves
    bool chooseCamera(const std::string& name);  // one of output.cameras; false for another
    bool playPath(const std::string& name);      // one of output.paths; false for another
    void stepPath();
    void drawCameraPanel();
    void setLayout(const std::string& name);  // one of layoutNames()
    void drawCursorPosition();
    void handleKeys();
    void renderPicture();
    void adaptScale();
    void drawPicture();
    void drawUi();
    void drawPanels();
    void drawOverlay();
    void drawSaveDialog();
    void edit(const std::string& key, const Json& value);
    Frame finalFrame();
    void screenshot(const fs::path& file);
    void captureWindow();
    void saveTo(const fs::path& file, bool backup);
    std::vector<std::string> sceneEdits() const;
    float panelWidth() const;
    glm::dvec2 pictureOrigin() const;  // window pixels (ImGui's), top left
    glm::ivec2 pictureSize() const;
    glm::ivec2 pictureFramebufferSize() const;
    bool runScript();  // false: quit
    bool stepAction(const Action& a);

    ViewOptions options_;
    std::shared_ptr<GpuContext> gpu_;  // the window's context: destroyed after every GL object below
    LiveScene live_;
    FileWatcher watcher_;
    GLFWwindow* window_ = nullptr;
    std::string glslVersion_;  // ImGui keeps the pointer

    Camera camera_, sceneCamera_;
    std::vector<std::string> cameraNames_, pathNames_;  // the shown scene's, read when it loads
    std::string cameraName_;                  // the named camera chosen, while camera_ is still it
    std::optional<CameraPath> path_;          // the path playing, one of its frames per drawn frame
    int pathFrame_ = 0;
    bool pathPlaying_ = false;
    FrameRequest base_;
    int shownGeneration_ = 0;
    std::unique_ptr<gl::Framebuffer> shown_;  // the last picture, at its own size
    bool final_ = false;                      // shown_ is full size and quality
    bool dirty_ = true;
    float scale_ = 0.3f;                      // draft resolution while interacting
    double frameMs_ = 0, uiMs_ = 0;
    double overheadMs_ = 10;                  // a frame's time besides rendering: UI, upload, swap
    int frameCount_ = 0;
    std::optional<SliceDrag> sliceDrag_;      // a drag that started on a slice view moves its plane
    double sliceDragged_ = 0;                 // pixels upward since it started
    bool dragging_ = false, scriptDrag_ = false, playing_ = false, showPanels_ = true, showHelp_ = false, askSave_ = false;
    Clock::time_point lastEdit_ = Clock::now() - std::chrono::hours(1), lastTick_ = Clock::now();
    int reloadsSeen_ = 0;
    std::optional<Clock::time_point> changeSeen_;  // a watched file changed: time it until shown
    std::optional<Clock::time_point> refinePending_;  // ... and until shown at full quality
    int screenshots_ = 0;
    std::string notice_;

    std::vector<Action> script_;
    size_t nextAction_ = 0;
    Clock::time_point actionStart_ = Clock::now(), dragStart_;
    int framesLeft_ = 0;
    bool actionStarted_ = false;
    int exitCode_ = 0;
    fs::path capture_;  // write the window, panels included, after the next draw
    std::optional<Clock::time_point> written_;  // the script wrote a file the watcher has not reported yet
};

void Viewer::startUi()
{
    // --size is the picture's; the panels' column comes beside it.
    const glm::ivec2 size = parseWindowSize(options_.size);
    gpu_ = GpuContext::openWindow(size.x + static_cast<int>(kPanelWidth), size.y, "mgr view: " + live_.path().string());
    window_ = static_cast<GLFWwindow*>(gpu_->gl().nativeWindow());
    glfwSwapInterval(0);  // frame times are the renderer's, not the display's
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini beside the user's files
    ImGui::StyleColorsDark();
    ImGui_ImplGlfw_InitForOpenGL(window_, true);
    // The panels' shaders use the GLSL version MGR's own shaders are written in.
    const std::string vertex = readFile(shaderDir() / "compositors" / "fullscreen.vert.glsl");
    glslVersion_ = vertex.substr(0, vertex.find('\n'));
    ImGui_ImplOpenGL3_Init(glslVersion_.c_str());
}

void Viewer::stopUi()
{
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
}

void Viewer::pollFiles()
{
    const auto changed = watcher_.changes();
    if (changed.empty()) return;
    for (const auto& f : changed) std::cerr << "mgr view: changed " << f.string() << "\n";
    written_.reset();
    if (!changeSeen_) changeSeen_ = Clock::now();
    live_.reload();
}

void Viewer::pollScene()
{
    const bool changed = live_.poll();
    if (live_.reloadsDone() != reloadsSeen_ && live_.generation() == shownGeneration_)
        changeSeen_.reset();  // an error, the same or another: nothing new to show
    reloadsSeen_ = live_.reloadsDone();
    if (!changed) return;
    watcher_.watch(live_.files());
    if (live_.generation() == shownGeneration_) return;
    const bool first = shownGeneration_ == 0;
    shownGeneration_ = live_.generation();
    if (!first) lastEdit_ = Clock::now();  // a draft at once; the full picture (and what it defers) when idle
    const FrameRequest request = outputRequest(*live_.scene());
    base_.background = request.background;
    cameraNames_ = cameraNames(*live_.scene());
    pathNames_ = pathNames(*live_.scene());
    if (first || !(request.camera == sceneCamera_)) {
        sceneCamera_ = request.camera;
        camera_ = request.camera;
    }
    dirty_ = true;
}

// The panels sit in a column on the left, the picture fills the rest of the window: nothing
// covers it but the small overlays (status, errors, the cursor's position).
float Viewer::panelWidth() const
{
    const float width = ImGui::GetIO().DisplaySize.x;
    return showPanels_ ? std::min(kPanelWidth, 0.6f * width) : 0.0f;
}

glm::dvec2 Viewer::pictureOrigin() const { return {panelWidth(), 0.0}; }

glm::ivec2 Viewer::pictureSize() const
{
    const ImGuiIO& io = ImGui::GetIO();
    return glm::max(glm::ivec2(static_cast<int>(io.DisplaySize.x - panelWidth()), static_cast<int>(io.DisplaySize.y)), glm::ivec2(16));
}

glm::ivec2 Viewer::pictureFramebufferSize() const
{
    int width = 0, height = 0;
    glfwGetFramebufferSize(window_, &width, &height);
    const float scale = width / std::max(ImGui::GetIO().DisplaySize.x, 1.0f);  // HiDPI: framebuffer pixels per window pixel
    return glm::max(glm::ivec2(width - static_cast<int>(panelWidth() * scale), height), glm::ivec2(16));
}

bool Viewer::interacting() const
{
    return dragging_ || scriptDrag_ || playing_ || ImGui::IsAnyItemActive() || msSince(lastEdit_) < 300.0;
}

// Moves the slice under `pixel` by `upward` pixels from where its drag started: the drag edits
// the parameter that places its plane, as the panels would.
bool Viewer::dragSlice(glm::dvec2 pixel, double upward)
{
    if (!sliceDrag_) sliceDrag_ = live_.source()->sliceAt(pixel, pictureSize());
    if (!sliceDrag_) return false;
    sliceDragged_ += upward;
    edit(sliceDrag_->key, sliceDrag_->value + sliceDragged_ * sliceDrag_->mmPerPixel);
    return true;
}

// The scene's first shape.flashlight, with its centre and radius as edited so far.
struct FlashlightGrip {
    std::string id;
    glm::dvec3 centre{0.0};
    double radius = 1.0;
};
std::optional<FlashlightGrip> flashlightOf(const Scene& scene, const std::map<std::string, Json>& edits)
{
    for (const NodeSpec& n : scene.nodes) {
        if (n.type != "shape.flashlight") continue;
        auto value = [&](const std::string& key) {
            const auto e = edits.find(n.id + "." + key);
            return e != edits.end() ? e->second : n.params.at(key);
        };
        const Json c = value("center");
        return FlashlightGrip{n.id, {c.at(0).get<double>(), c.at(1).get<double>(), c.at(2).get<double>()}, value("radius").get<double>()};
    }
    return std::nullopt;
}

// Moves the flashlight by `pixels` (x right, y down) in the view plane through its centre, so
// that it follows the cursor, and scales its radius by 1.1 per wheel step.
bool Viewer::moveFlashlight(glm::dvec2 pixels, double wheel)
{
    if (!live_.scene() || !live_.source()) return false;
    const auto grip = flashlightOf(*live_.scene(), live_.edits());
    if (!grip) return false;
    const View v = makeView(camera_, live_.source()->bounds(), pictureSize());
    const glm::dvec3 forward = glm::normalize(v.target - v.eye);
    const glm::dvec3 rightAxis = glm::normalize(glm::cross(forward, glm::dvec3(0, 0, 1)));
    const glm::dvec3 up = glm::cross(rightAxis, forward);
    const double depth = std::max(glm::dot(grip->centre - v.eye, forward), 1e-3);
    const double perPixel = 2.0 * depth * std::tan(glm::radians(camera_.fov) / 2) / pictureSize().y;
    if (pixels != glm::dvec2(0.0)) {
        const glm::dvec3 c = grip->centre + rightAxis * (pixels.x * perPixel) - up * (pixels.y * perPixel);
        edit(grip->id + ".center", Json::array({c.x, c.y, c.z}));
    }
    if (wheel != 0) edit(grip->id + ".radius", std::clamp(grip->radius * std::pow(1.1, wheel), 0.1, 10000.0));
    return true;
}

void Viewer::handleMouse()
{
    const ImGuiIO& io = ImGui::GetIO();
    dragging_ = false;
    if (io.WantCaptureMouse) return;
    const bool left = ImGui::IsMouseDown(ImGuiMouseButton_Left), right = ImGui::IsMouseDown(ImGuiMouseButton_Right);
    const ImVec2 d = io.MouseDelta;
    if (io.KeyCtrl && ((left && (d.x != 0 || d.y != 0)) || io.MouseWheel != 0) &&
        moveFlashlight(left ? glm::dvec2(d.x, d.y) : glm::dvec2(0.0), io.MouseWheel)) {
        dragging_ = left;
        return;
    }
    if (!left) sliceDrag_.reset(), sliceDragged_ = 0;
    if (left && live_.source() && (sliceDrag_ || ImGui::IsMouseClicked(ImGuiMouseButton_Left))) {
        const glm::dvec2 at = glm::dvec2(io.MousePos.x, io.MousePos.y) - pictureOrigin();
        if ((sliceDrag_ || live_.source()->sliceAt(at, pictureSize())) && !right && !io.KeyShift) {
            if (d.y != 0) dragSlice(at, -d.y);
            else if (!sliceDrag_) sliceDrag_ = live_.source()->sliceAt(at, pictureSize());
            dragging_ = true;
            return;
        }
    }
    if ((left || right) && (d.x != 0 || d.y != 0)) {
        orbitCamera();
        if (right || io.KeyShift) {
            // Pan in the view plane, scaled so the point under the cursor follows it.
            const View v = makeView(camera_, live_.source()->bounds(), pictureSize());
            const glm::dvec3 forward = glm::normalize(v.target - v.eye);
            const glm::dvec3 rightAxis = glm::normalize(glm::cross(forward, glm::dvec3(0, 0, 1)));
            const glm::dvec3 up = glm::cross(rightAxis, forward);
            const double perPixel = 2.0 * glm::length(v.target - v.eye) * std::tan(glm::radians(camera_.fov) / 2) / pictureSize().y;
            camera_.target = v.target - rightAxis * (d.x * perPixel) + up * (d.y * perPixel);
        } else {
            camera_.azimuth -= 0.4 * d.x;
            camera_.elevation = std::clamp(camera_.elevation + 0.4 * d.y, -89.0, 89.0);
        }
        dirty_ = true;
    }
    dragging_ = left || right;
    if (io.MouseWheel != 0) {
        orbitCamera();
        const View v = makeView(camera_, live_.source()->bounds(), pictureSize());
        camera_.distance = glm::length(v.target - v.eye) * std::pow(0.9, io.MouseWheel);
        lastEdit_ = Clock::now();
        dirty_ = true;
    }
}

void Viewer::handleKeys()
{
    const ImGuiIO& io = ImGui::GetIO();
    if (io.WantCaptureKeyboard) return;
    auto pressed = [](int key) { return ImGui::IsKeyPressed(key); };
    if (io.KeyCtrl && pressed(GLFW_KEY_S)) {
        askSave_ = true;
        return;
    }
    if (pressed(GLFW_KEY_F1) || (pressed(GLFW_KEY_SLASH) && io.KeyShift)) showHelp_ = !showHelp_;
    if (pressed(GLFW_KEY_TAB)) showPanels_ = !showPanels_;
    if (pressed(GLFW_KEY_R)) camera_ = sceneCamera_, dirty_ = true;
    if (pressed(GLFW_KEY_L)) {
        const auto& names = layoutNames();
        const auto at = std::find(names.begin(), names.end(), live_.layout().empty() ? "scene" : live_.layout());
        setLayout(at == names.end() || at + 1 == names.end() ? names.front() : *(at + 1));
    }
    if (pressed(GLFW_KEY_SPACE)) playing_ = !playing_;
    if (pressed(GLFW_KEY_F5)) changeSeen_ = Clock::now(), live_.reload();
    if (pressed(GLFW_KEY_S) || pressed(GLFW_KEY_F12)) screenshot("mgr-view-" + std::to_string(screenshots_++) + ".png");
    if (pressed(GLFW_KEY_ESCAPE) || pressed(GLFW_KEY_Q)) glfwSetWindowShouldClose(window_, GLFW_TRUE);
    const double orbit = pressed(GLFW_KEY_LEFT) ? 5 : pressed(GLFW_KEY_RIGHT) ? -5 : 0;
    const double tilt = pressed(GLFW_KEY_UP) ? 5 : pressed(GLFW_KEY_DOWN) ? -5 : 0;
    const double zoom = pressed(GLFW_KEY_EQUAL) || pressed(GLFW_KEY_KP_ADD) ? 0.9 : pressed(GLFW_KEY_MINUS) || pressed(GLFW_KEY_KP_SUBTRACT) ? 1 / 0.9 : 1;
    if (orbit != 0 || tilt != 0 || zoom != 1) {
        orbitCamera();
        camera_.azimuth += orbit;
        camera_.elevation = std::clamp(camera_.elevation + tilt, -89.0, 89.0);
        if (zoom != 1) {
            const View v = makeView(camera_, live_.source()->bounds(), pictureSize());
            camera_.distance = glm::length(v.target - v.eye) * zoom;
        }
        lastEdit_ = Clock::now();
        dirty_ = true;
    }
}

// A draft (coarser steps, reduced size, nothing deferred is built) while the user interacts;
// the full picture once they stop.
void Viewer::renderPicture()
{
    if (!live_.source()) return;
    const bool draft = interacting();
    const glm::ivec2 area = pictureFramebufferSize();
    if (final_ && shown_ && shown_->size() != area) dirty_ = true;  // resized, or the panels shown or hidden
    if (!dirty_ && (final_ || draft)) return;
    FrameRequest r = base_;
    r.camera = camera_;
    r.draft = draft;
    r.stepScale = draft ? 2.0f : 1.0f;
    const float s = draft ? scale_ : 1.0f;
    r.size = glm::max(glm::ivec2(glm::vec2(area) * s), glm::ivec2(16));
    const auto t0 = Clock::now();
    const Frame frame = live_.source()->render(r);
    frameMs_ = msSince(t0);
    if (draft) adaptScale();
    if (!shown_ || shown_->size() != frame.size)
        shown_ = std::make_unique<gl::Framebuffer>(gl::FramebufferDesc{frame.size, GL_RGBA32F, false});
    const std::vector<float> rows = flipRows(frame.rgba, frame.size, 4);
    glTextureSubImage2D(shown_->color().id(), 0, 0, 0, frame.size.x, frame.size.y, GL_RGBA, GL_FLOAT, rows.data());
    final_ = !draft;
    dirty_ = false;
    if (changeSeen_ && live_.generation() == shownGeneration_) {
        std::cerr << "mgr view: reloaded: edit to first frame " << static_cast<int>(msSince(*changeSeen_)) << " ms\n";
        refinePending_ = changeSeen_;
        changeSeen_.reset();
    } else if (refinePending_ && final_) {
        std::cerr << "mgr view: edit to full-quality frame " << static_cast<int>(msSince(*refinePending_)) << " ms\n";
        refinePending_.reset();
    }
}

// Pixels cost time in proportion, so the scale follows the square root of the time left for
// rendering in the budget over the time the last draft took (by at most 0.8x .. 1.25x a frame).
void Viewer::adaptScale()
{
    const double renderBudget = std::max(options_.budgetMs - overheadMs_, 0.3 * options_.budgetMs);
    const float step = std::clamp(static_cast<float>(std::sqrt(renderBudget / std::max(frameMs_, 1.0))), 0.8f, 1.25f);
    scale_ = std::clamp(scale_ * step, 0.15f, 1.0f);
}

void Viewer::drawPicture()
{
    int width = 0, height = 0;
    glfwGetFramebufferSize(window_, &width, &height);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, width, height);
    glClearColor(base_.background.r, base_.background.g, base_.background.b, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    if (!shown_) return;
    const glm::ivec2 size = shown_->size();
    const int left = width - pictureFramebufferSize().x;  // right of the panels
    glBlitNamedFramebuffer(shown_->id(), 0, 0, 0, size.x, size.y, left, 0, width, height, GL_COLOR_BUFFER_BIT, GL_LINEAR);
}

void Viewer::edit(const std::string& key, const Json& value)
{
    live_.setEdit(key, value);
    live_.reload();
    lastEdit_ = Clock::now();
}

// The world point under the cursor, in mm, where the view has one per pixel (slice views).
void Viewer::drawCursorPosition()
{
    const ImGuiIO& io = ImGui::GetIO();
    const glm::dvec2 at = glm::dvec2(io.MousePos.x, io.MousePos.y) - pictureOrigin();
    if (!live_.source() || io.WantCaptureMouse || at.x < 0 || at.y < 0) return;
    const auto world = live_.source()->worldAt(at, pictureSize());
    if (!world) return;
    ImGui::SetNextWindowPos({panelWidth() + 10, io.DisplaySize.y - 10}, ImGuiCond_Always, {0, 1});
    ImGui::Begin("cursor", nullptr, ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoInputs | ImGuiWindowFlags_AlwaysAutoResize);
    ImGui::Text("%.1f, %.1f, %.1f mm (LPS)", world->x, world->y, world->z);
    ImGui::End();
}

// The radiologist's six views: the camera anterior (A, the default azimuth 0), posterior,
// on the patient's left or right, above (S) or below (I); the target and distance stay.
bool Viewer::standardView(const std::string& side)
{
    static const std::map<std::string, std::pair<double, double>> kViews{
        {"A", {0, 0}}, {"P", {180, 0}}, {"L", {90, 0}}, {"R", {-90, 0}}, {"S", {0, 89}}, {"I", {0, -89}}};
    const auto it = kViews.find(side);
    if (it == kViews.end()) return false;
    orbitCamera();
    camera_.azimuth = it->second.first;
    camera_.elevation = it->second.second;
    dirty_ = true;
    return true;
}

void Viewer::orbitCamera()
{
    pathPlaying_ = false;
    cameraName_.clear();
    if (camera_.pose && live_.source()) camera_ = orbitOf(camera_, live_.source()->bounds());
}

bool Viewer::chooseCamera(const std::string& name)
{
    const auto camera = live_.scene() ? namedCamera(*live_.scene(), name) : std::nullopt;
    if (!camera) return false;
    pathPlaying_ = false;
    camera_ = *camera;
    cameraName_ = name;
    dirty_ = true;
    return true;
}

bool Viewer::playPath(const std::string& name)
{
    path_ = live_.scene() ? namedPath(*live_.scene(), name) : std::nullopt;
    if (!path_ || !live_.source()) return false;
    pathFrame_ = 0;
    pathPlaying_ = true;
    cameraName_.clear();
    return true;
}

// The next frame of the playing path: its camera, and its time where its keys set one.
void Viewer::stepPath()
{
    if (!pathPlaying_ || !path_ || !live_.source()) return;
    const PathSample sample = sampleCameraPath(*path_, pathFraction(*path_, pathFrame_), live_.source()->bounds());
    camera_ = sample.camera;
    if (sample.time) base_.time = *sample.time;
    dirty_ = true;
    if (++pathFrame_ >= path_->frames) pathPlaying_ = false;
}

// A layout's nodes are the viewer's: their edits (slice drags) go with the layout.
void Viewer::setLayout(const std::string& name)
{
    const std::string wanted = name == "scene" ? "" : name;
    if (wanted == live_.layout()) return;
    sliceDrag_.reset();
    live_.setLayout(wanted);
    changeSeen_ = Clock::now();
    live_.reload();
}

void Viewer::drawCameraPanel()
{
    if (!ImGui::CollapsingHeader("camera", ImGuiTreeNodeFlags_DefaultOpen)) return;
    for (const char* side : {"A", "P", "L", "R", "S", "I"}) {
        if (ImGui::SmallButton(side)) standardView(side);
        ImGui::SameLine();
    }
    if (ImGui::SmallButton("reset")) camera_ = sceneCamera_, cameraName_.clear(), pathPlaying_ = false, dirty_ = true;
    if (camera_.pose)
        ImGui::Text("posed at (%.0f, %.0f, %.0f) mm", camera_.pose->position.x, camera_.pose->position.y, camera_.pose->position.z);
    else
        ImGui::Text("azimuth %.0f, elevation %.0f", camera_.azimuth, camera_.elevation);
    if (!cameraNames_.empty() && ImGui::BeginCombo("view", cameraName_.c_str())) {
        for (const std::string& name : cameraNames_)
            if (ImGui::Selectable(name.c_str(), name == cameraName_)) chooseCamera(name);
        ImGui::EndCombo();
    }
    for (const std::string& name : pathNames_) {
        if (ImGui::SmallButton(("play " + name).c_str())) playPath(name);
        ImGui::SameLine();
    }
    if (pathPlaying_) ImGui::Text("frame %d of %d", pathFrame_, path_->frames);
    else ImGui::NewLine();
    const std::string current = live_.layout().empty() ? "scene" : live_.layout();
    if (ImGui::BeginCombo("layout", current.c_str())) {
        for (const std::string& name : layoutNames())
            if (ImGui::Selectable(name.c_str(), name == current)) setLayout(name);
        ImGui::EndCombo();
    }
    float fov = static_cast<float>(camera_.fov);
    if (ImGui::SliderFloat("field of view", &fov, 5.0f, 90.0f, "%.0f deg")) camera_.fov = fov, dirty_ = true, lastEdit_ = Clock::now();
}

void Viewer::drawPanels()
{
    ImGui::SetNextWindowPos({0, 0}, ImGuiCond_Always);
    ImGui::SetNextWindowSize({panelWidth(), ImGui::GetIO().DisplaySize.y}, ImGuiCond_Always);
    ImGui::Begin("Scene", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
    ImGui::PushItemWidth(ImGui::GetWindowWidth() * 0.5f);  // room for the parameter names
    ImGui::Text("%s", live_.path().filename().string().c_str());
    ImGui::SameLine();
    if (ImGui::SmallButton("?")) showHelp_ = !showHelp_;
    ImGui::Text("frame %.1f ms (%s, %d%%), UI %.1f ms", frameMs_, final_ ? "final" : "draft", final_ ? 100 : static_cast<int>(scale_ * 100), uiMs_);
    float time = static_cast<float>(base_.time);
    if (ImGui::SliderFloat("time", &time, 0.0f, 1.0f)) base_.time = time, dirty_ = true, lastEdit_ = Clock::now();
    ImGui::SameLine();
    if (ImGui::SmallButton(playing_ ? "pause" : "play")) playing_ = !playing_;
    if (const auto edits = sceneEdits(); !edits.empty()) {
        ImGui::Text("%zu edited values", edits.size());
        ImGui::SameLine();
        if (ImGui::SmallButton("save...")) askSave_ = true;
        ImGui::SameLine();
        if (ImGui::SmallButton("revert")) live_.clearEdits(), live_.reload();
    }
    drawCameraPanel();
    ImGui::Separator();
    const auto histograms = [this](const std::string& id) { return live_.histogramFor(id); };
    for (const Edit& e : drawControls(live_.controls(), live_.edits(), histograms)) edit(e.key, e.value);
    ImGui::PopItemWidth();
    ImGui::End();
}

void Viewer::drawOverlay()
{
    const ImGuiIO& io = ImGui::GetIO();
    const std::string& error = live_.error();
    if (!error.empty()) {
        ImGui::SetNextWindowPos({panelWidth() + 10, io.DisplaySize.y - 10}, ImGuiCond_Always, {0, 1});
        ImGui::SetNextWindowSize({io.DisplaySize.x - panelWidth() - 20, 0});
        ImGui::Begin("error", nullptr, ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoInputs | ImGuiWindowFlags_AlwaysAutoResize);
        ImGui::PushStyleColor(ImGuiCol_Text, IM_COL32(255, 110, 100, 255));
        ImGui::TextWrapped("%s", error.c_str());
        ImGui::PopStyleColor();
        ImGui::TextUnformatted(live_.source() ? "Showing the last good scene; fix the file to reload." : "Fix the file to load the scene.");
        ImGui::End();
    }
    drawCursorPosition();
    if (live_.busy() || !notice_.empty()) {
        ImGui::SetNextWindowPos({io.DisplaySize.x - 10, 10}, ImGuiCond_Always, {1, 0});
        ImGui::Begin("status", nullptr, ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoInputs | ImGuiWindowFlags_AlwaysAutoResize);
        ImGui::TextUnformatted(live_.busy() ? "reloading..." : notice_.c_str());
        ImGui::End();
    }
    if (showHelp_) {
        ImGui::SetNextWindowPos({io.DisplaySize.x / 2, io.DisplaySize.y / 2}, ImGuiCond_Appearing, {0.5f, 0.5f});
        ImGui::Begin("Help", &showHelp_, ImGuiWindowFlags_AlwaysAutoResize);
        ImGui::TextUnformatted(kHelp);
        ImGui::End();
    }
}

// The panel edits, and the camera where it moved from the scene's (only what changed).
std::vector<std::string> Viewer::sceneEdits() const
{
    std::vector<std::string> edits = live_.editTexts();
    auto number = [](double v) {
        std::ostringstream out;
        out << std::setprecision(6) << v;
        return out.str();
    };
    auto add = [&](const char* key, double now, double before) {
        if (std::abs(now - before) > 1e-9) edits.push_back(std::string("output.camera.") + key + "=" + number(now));
    };
    if (!cameraName_.empty() && camera_ != sceneCamera_) {  // a named camera chosen: the scene starts at it
        edits.push_back("output.camera=" + cameraName_);
        return edits;
    }
    if (camera_.pose) return edits;  // a frame of a path: not the scene's camera
    add("azimuth", camera_.azimuth, sceneCamera_.azimuth);
    add("elevation", camera_.elevation, sceneCamera_.elevation);
    add("fov", camera_.fov, sceneCamera_.fov);
    if (camera_.distance && camera_.distance != sceneCamera_.distance)
        edits.push_back("output.camera.distance=" + number(*camera_.distance));
    if (camera_.target && camera_.target != sceneCamera_.target)
        edits.push_back("output.camera.target=[" + number(camera_.target->x) + ", " + number(camera_.target->y) + ", " +
                        number(camera_.target->z) + "]");
    return edits;
}

void Viewer::saveTo(const fs::path& file, bool backup)
{
    try {
        bool inPlace = false;
        const std::string text = editedSceneText(readFile(live_.path()), live_.path().string(), sceneEdits(), &inPlace);
        if (backup) fs::copy_file(live_.path(), fs::path(live_.path().string() + ".bak"), fs::copy_options::overwrite_existing);
        writeFileAtomically(file, text);
        notice_ = "saved " + file.string() + (inPlace ? "" : " (written again from its data: comments not kept)");
        std::cerr << "mgr view: " << notice_ << (backup ? " (the old file is " + live_.path().string() + ".bak)" : "") << "\n";
        if (fs::absolute(file).lexically_normal() == fs::absolute(live_.path()).lexically_normal()) live_.clearEdits();
    } catch (const std::exception& e) {
        notice_ = std::string("not saved: ") + e.what();
        std::cerr << "mgr view: " << notice_ << "\n";
    }
}

fs::path editedName(const fs::path& scene) { return scene.parent_path() / (scene.stem().string() + "-edited" + scene.extension().string()); }

// Never silent: overwrite (keeping a backup) or write a new file; yaml-cpp drops comments.
void Viewer::drawSaveDialog()
{
    if (askSave_) ImGui::OpenPopup("Save edits");
    askSave_ = false;
    if (!ImGui::BeginPopupModal("Save edits", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
    ImGui::Text("%zu edited values (panel edits and the camera).", sceneEdits().size());
    ImGui::TextUnformatted("Only these values change in the file; its comments, order and layout stay.");
    const std::string overwrite = "Overwrite " + live_.path().filename().string() + " (backup .bak)";
    const std::string saveAs = "Save as " + editedName(live_.path()).filename().string();
    if (ImGui::Button(overwrite.c_str())) saveTo(live_.path(), true), ImGui::CloseCurrentPopup();
    if (ImGui::Button(saveAs.c_str())) saveTo(editedName(live_.path()), false), ImGui::CloseCurrentPopup();
    if (ImGui::Button("Cancel")) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
}

void Viewer::drawUi()
{
    if (showPanels_) drawPanels();
    drawOverlay();
    drawSaveDialog();
}

Frame Viewer::finalFrame()
{
    FrameRequest r = base_;
    r.camera = camera_;
    r.size = pictureFramebufferSize();
    return live_.source()->render(r);
}

void Viewer::screenshot(const fs::path& file)
{
    if (!live_.source()) {
        std::cerr << "mgr view: no picture yet for " << file.string() << "\n";
        return;
    }
    writeFrame(finalFrame(), file);
    notice_ = "wrote " + file.string();
    std::cerr << "mgr view: " << notice_ << "\n";
}

void Viewer::captureWindow()
{
    Frame f;
    glfwGetFramebufferSize(window_, &f.size.x, &f.size.y);
    f.rgba.resize(4 * static_cast<size_t>(f.size.x) * f.size.y);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    glReadBuffer(GL_BACK);
    glReadPixels(0, 0, f.size.x, f.size.y, GL_RGBA, GL_FLOAT, f.rgba.data());
    f.rgba = flipRows(f.rgba, f.size, 4);
    writeFrame(f, capture_);
    std::cerr << "mgr view: captured the window to " << capture_.string() << "\n";
    capture_.clear();
}

// Runs the current action; true when it is finished.
bool Viewer::stepAction(const Action& a)
{
    const fs::path dir = fs::path(options_.script).parent_path();
    auto at = [&](const std::string& name) { return fs::path(name).is_absolute() ? fs::path(name) : dir / name; };
    if (a.kind == "path") {  // plays the path, one of its frames per drawn frame
        if (!actionStarted_ && !playPath(a.args.get<std::string>())) {
            std::cerr << options_.script << ":" << a.line << ": the scene has no camera path '" << a.args.get<std::string>() << "'\n";
            exitCode_ = 1;
        }
        actionStarted_ = true;
        return !pathPlaying_;
    }
    if (a.kind == "frames" || a.kind == "drag") {
        if (!actionStarted_) framesLeft_ = a.kind == "frames" ? a.args.get<int>() : a.args["frames"].get<int>();
        if (a.kind == "drag") {
            if (!actionStarted_) dragStart_ = Clock::now();
            scriptDrag_ = true;
            orbitCamera();
            camera_.azimuth += a.args.value("azimuth", 90.0) / a.args["frames"].get<int>();
            dirty_ = true;
            if (framesLeft_ == 1) {
                const double ms = msSince(dragStart_);
                std::printf("drag: %d frames in %.0f ms, %.1f fps (draft %d%% of the window; last frame: render %.1f ms, UI %.1f ms)\n",
                            a.args["frames"].get<int>(), ms, 1000.0 * a.args["frames"].get<int>() / ms,
                            static_cast<int>(scale_ * 100), frameMs_, uiMs_);
                std::fflush(stdout);
                scriptDrag_ = false;
            }
        }
        actionStarted_ = true;
        return --framesLeft_ <= 0;
    }
    actionStarted_ = true;
    if (a.kind == "idle" && written_ && msSince(*written_) > 3000) {
        std::cerr << options_.script << ":" << a.line << ": the file written is not watched: no reload in 3 s\n";
        written_.reset();
        exitCode_ = 1;
    }
    if (a.kind == "idle") return !written_ && !live_.busy() && !changeSeen_ && !refinePending_ && (final_ || !live_.source()) && !interacting();
    if (a.kind == "set")
        for (auto it = a.args.begin(); it != a.args.end(); ++it) edit(it.key(), it.value());
    if (a.kind == "write" || a.kind == "replace") {
        const std::string text = a.args.contains("text") ? a.args["text"].get<std::string>() : readFile(at(a.args["from"].get<std::string>()));
        const fs::path target = at(a.args["file"].get<std::string>());
        const fs::path written = a.kind == "write" ? target : target.parent_path() / ("." + target.filename().string() + ".swp");
        std::ofstream(written, std::ios::binary | std::ios::trunc) << text;
        if (a.kind == "replace") fs::rename(written, target);
        written_ = Clock::now();
    }
    if (a.kind == "slice_drag") {
        const glm::dvec2 at = glm::dvec2(a.args["x"].get<double>(), a.args["y"].get<double>()) * glm::dvec2(pictureSize());
        sliceDrag_.reset();
        sliceDragged_ = 0;
        if (!live_.source() || !dragSlice(at, a.args["pixels"].get<double>())) {
            std::cerr << options_.script << ":" << a.line << ": no slice view at (" << at.x << ", " << at.y << ")\n";
            exitCode_ = 1;
        }
        sliceDrag_.reset();
        sliceDragged_ = 0;
    }
    if (a.kind == "flashlight" && !moveFlashlight({a.args.value("dx", 0.0), a.args.value("dy", 0.0)}, a.args.value("wheel", 0.0))) {
        std::cerr << options_.script << ":" << a.line << ": the scene has no shape.flashlight\n";
        exitCode_ = 1;
    }
    if (a.kind == "layout") setLayout(a.args.get<std::string>());
    if (a.kind == "view" && !standardView(a.args.get<std::string>())) {
        std::cerr << options_.script << ":" << a.line << ": the views are A, P, L, R, S and I\n";
        exitCode_ = 1;
    }
    if (a.kind == "camera" && a.args.is_string() && !chooseCamera(a.args.get<std::string>())) {
        std::cerr << options_.script << ":" << a.line << ": the scene has no camera '" << a.args.get<std::string>() << "'\n";
        exitCode_ = 1;
    }
    if (a.kind == "camera" && a.args.is_object()) {
        orbitCamera();
        camera_.azimuth = a.args.value("azimuth", camera_.azimuth);
        camera_.elevation = a.args.value("elevation", camera_.elevation);
        if (a.args.contains("distance")) camera_.distance = a.args["distance"].get<double>();
        if (a.args.contains("fov")) camera_.fov = a.args["fov"].get<double>();
        dirty_ = true;
    }
    if (a.kind == "screenshot") screenshot(at(a.args.get<std::string>()));
    if (a.kind == "capture") capture_ = at(a.args.get<std::string>());
    if (a.kind == "save") saveTo(at(a.args.get<std::string>()), false);
    if (a.kind == "stats") {
        const GpuContext& gpu = *gpu_;
        std::cout << "stats " << (a.args.is_string() ? a.args.get<std::string>() : a.args.dump()) << " rss_kib=" << residentKib()
                  << " gl_objects=" << gl::Handle::live() << " uploads=" << gpu.uploadsHeld() << " programs=" << gpu.programsHeld()
                  << std::endl;
    }
    if (a.kind == "expect") {
        const bool wantError = a.args.value("error", false);
        const std::string contains = a.args.value("contains", "");
        const bool ok = wantError == !live_.error().empty() && live_.error().find(contains) != std::string::npos;
        if (!ok) {
            std::cerr << options_.script << ":" << a.line << ": expectation failed: error is '" << live_.error() << "'\n";
            exitCode_ = 1;
        }
    }
    return true;
}

bool Viewer::runScript()
{
    while (nextAction_ < script_.size()) {
        const Action& a = script_[nextAction_];
        if (msSince(actionStart_) < a.after * 1000.0) return true;
        if (a.kind == "quit") return false;
        if (!stepAction(a)) return true;
        ++nextAction_;
        actionStarted_ = false;
        actionStart_ = Clock::now();
        if (a.kind == "frames" || a.kind == "drag" || a.kind == "idle" || a.kind == "capture") return true;  // one frame each
    }
    return false;  // the script is done
}

int Viewer::run()
{
    if (!options_.script.empty()) script_ = loadScript(options_.script);
    startUi();
    live_.reload();
    watcher_.watch(live_.files());
    int drawn = 0;
    while (!glfwWindowShouldClose(window_)) {
        glfwPollEvents();
        pollFiles();
        pollScene();
        if (options_.frames > 0 && !live_.busy() && !live_.source()) break;  // the first load failed
        const auto loopStart = Clock::now(), uiStart = loopStart;
        ImGui_ImplOpenGL3_NewFrame();
        ImGui_ImplGlfw_NewFrame();
        ImGui::NewFrame();
        if (live_.source()) {
            handleMouse();
            handleKeys();
        }
        drawUi();
        stepPath();
        if (playing_) {
            base_.time = std::fmod(base_.time + std::chrono::duration<double>(Clock::now() - lastTick_).count() / 5.0, 1.0);
            dirty_ = true;
        }
        lastTick_ = Clock::now();
        ImGui::Render();
        uiMs_ = msSince(uiStart);
        renderPicture();
        drawPicture();
        ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
        if (!capture_.empty()) captureWindow();
        glfwSwapBuffers(window_);
        if (!final_) overheadMs_ = 0.8 * overheadMs_ + 0.2 * std::max(msSince(loopStart) - frameMs_, 0.0);
        ++frameCount_;
        if (live_.source()) ++drawn;
        const bool loaded = live_.generation() > 0 || !live_.error().empty();
        if (!options_.script.empty() && loaded && !runScript()) break;
        if (options_.frames > 0 && drawn >= options_.frames && !live_.busy()) {
            if (!options_.screenshot.empty()) screenshot(options_.screenshot);
            break;
        }
    }
    const bool failed = !live_.source() && !live_.error().empty();
    stopUi();
    if (failed && options_.frames > 0) return 2;  // the error is on stderr already
    return exitCode_;
}

}  // namespace

int viewCommand(const cli::SceneOptions& scene, const ViewOptions& options)
{
    if (!options.screenshot.empty() && options.frames <= 0)
        throw SceneError({"command line", 0, 0}, "", "--screenshot", "needs --frames N");
    if (!options.series.empty() && !cli::isVolumeSource(scene.scene))
        throw SceneError({"command line", 0, 0}, "", "--series", "is for a DICOM folder or DICOMDIR, not a scene");
    if (!cli::isVolumeSource(scene.scene)) {
        cli::checkIsScene(scene.scene);
        Viewer viewer(scene, options);
        return viewer.run();
    }
    // A volume: shown in a default scene written to a folder of its own (Ctrl+S saves it elsewhere).
    const std::string text = cli::defaultVolumeScene(scene.scene, options.series);  // reads it: errors before any file
    const fs::path dir = fs::temp_directory_path() / ("mgr-view-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    const fs::path source = fs::path(scene.scene).lexically_normal();  // "dicom/" names its folder
    const fs::path file = dir / ((source.has_filename() ? source : source.parent_path()).stem().string() + ".yaml");
    std::ofstream(file) << text;
    std::cerr << "mgr view: " << scene.scene << (cli::isVolumeFile(scene.scene) ? " is a volume" : " holds a DICOM series")
              << "; showing it in a default scene, " << file.string() << "\n";
    cli::SceneOptions shown = scene;
    shown.scene = file.string();
    Viewer viewer(shown, options);
    const int code = viewer.run();
    std::error_code ec;
    fs::remove_all(dir, ec);
    return code;
}

}  // namespace mgr::viewer
