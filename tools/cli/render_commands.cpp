#include "tools/cli/render_commands.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <optional>

#include "runtime/render/gpu_context.h"
#include "nodes/shader/fragment.h"
#include "runtime/glsl/fragment_cache.h"
#include "runtime/glsl/program_builder.h"
#include "runtime/engine/node_context.h"
#include "runtime/base/paths.h"
#include "runtime/engine/editor_schema.h"
#include "runtime/render/image_compare.h"
#include "runtime/render/output.h"
#include "runtime/render/video.h"
#include "runtime/base/text.h"

namespace mgr::cli {

namespace fs = std::filesystem;

namespace {

SceneError commandLineError(const std::string& option, const std::string& message)
{
    return SceneError({"command line", 0, 0}, "", option, message);
}

glm::ivec2 parseSize(const std::string& text)
{
    const auto parts = split(text, 'x');
    int w = 0, h = 0;
    if (parts.size() != 2 || std::sscanf(text.c_str(), "%dx%d", &w, &h) != 2 || w < 1 || h < 1 || w > 16384 || h > 16384)
        throw commandLineError("--size", "expected WxH between 1x1 and 16384x16384, got '" + text + "'");
    return {w, h};
}

struct FrameRange {
    int first = 0, last = 1, step = 1;
};

FrameRange parseFrames(const std::string& text)
{
    FrameRange r;
    if (std::sscanf(text.c_str(), "%d:%d:%d", &r.first, &r.last, &r.step) < 2 || r.step < 1 || r.last <= r.first)
        throw commandLineError("--frames", "expected A:B[:STEP] with A < B and STEP >= 1, got '" + text + "'");
    return r;
}

// out.png -> out_0007.png
fs::path numbered(const fs::path& file, int frame)
{
    char suffix[16];
    std::snprintf(suffix, sizeof suffix, "_%04d", frame);
    return file.parent_path() / (file.stem().string() + suffix + file.extension().string());
}

// A whole string as a finite number, else nothing.
std::optional<double> number(const std::string& text)
{
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(v)) return std::nullopt;
    return v;
}

// The times of --time: T, or A:B:STEP from A up to B, both ends included.
std::vector<double> parseTimes(const std::string& text)
{
    const auto fail = [&] {
        return commandLineError("--time", "expected T or A:B:STEP with times in [0, 1], A < B and STEP > 0, got '" + text + "'");
    };
    const auto parts = split(text, ':');
    std::vector<double> numbers;
    for (const auto& part : parts) {
        const auto value = number(part);
        if (!value) throw fail();
        numbers.push_back(*value);
    }
    if (numbers.size() == 1 && numbers[0] >= 0 && numbers[0] <= 1) return numbers;
    if (numbers.size() != 3 || numbers[0] < 0 || numbers[1] > 1 || numbers[0] >= numbers[1] || numbers[2] <= 0) throw fail();
    const double steps = std::floor((numbers[1] - numbers[0]) / numbers[2] + 1e-9);
    if (steps > 100000) throw commandLineError("--time", "more than 100000 frames in '" + text + "'");
    std::vector<double> times;
    for (int k = 0; k <= static_cast<int>(steps); ++k) times.push_back(numbers[0] + k * numbers[2]);
    return times;
}

struct NumberedRequest {
    int number = 0;  // OUT_NNNN
    FrameRequest request;
    double along = -1;  // where on the camera path, [0, 1]; below 0: no path
};

// What a render writes: an orbit (--frames, time going 0 to 1 with it), a camera path
// (--path, all its frames or --frames of them), a time sweep with the camera fixed
// (--time A:B:STEP), or one frame (at --time T, else the scene's time).
std::vector<NumberedRequest> frameSequence(const FrameRequest& base, const RenderOptions& options,
                                           const std::optional<CameraPath>& path)
{
    if (!options.frames.empty() && !options.time.empty())
        throw commandLineError("--time", "give --frames (an orbit) or --time (a sweep with the camera fixed), not both");
    if (path && !options.time.empty())
        throw commandLineError("--time", "a camera path sets the time along it (its keys' 'time'): give --path or --time");
    std::vector<NumberedRequest> out;
    if (path) {
        FrameRange range{0, path->frames, 1};
        if (!options.frames.empty()) range = parseFrames(options.frames);
        if (range.last > path->frames)
            throw commandLineError("--frames", "the path '" + options.path + "' has frames 0 to " + std::to_string(path->frames - 1));
        for (int f = range.first; f < range.last; f += range.step) out.push_back({f, base, pathFraction(*path, f)});
        return out;
    }
    if (!options.frames.empty()) {
        const FrameRange range = parseFrames(options.frames);
        for (int f = range.first; f < range.last; f += range.step) {
            FrameRequest r = base;
            const double u = static_cast<double>(f - range.first) / (range.last - range.first);
            r.camera.azimuth = base.camera.azimuth + 360.0 * u;  // an orbit about the superior axis
            r.time = u;
            out.push_back({f, r});
        }
        return out;
    }
    const std::vector<double> times = options.time.empty() ? std::vector<double>{base.time} : parseTimes(options.time);
    for (size_t k = 0; k < times.size(); ++k) {
        FrameRequest r = base;
        r.time = times[k];
        out.push_back({static_cast<int>(k), r});
    }
    return out;
}

// A frame of the path as the source's bounds place its orbit keys.
FrameRequest onPath(const NumberedRequest& f, const std::optional<CameraPath>& path, const Bounds& bounds)
{
    if (!path || f.along < 0) return f.request;
    const PathSample sample = sampleCameraPath(*path, f.along, bounds);
    FrameRequest r = f.request;
    r.camera = sample.camera;
    if (sample.time) r.time = *sample.time;
    return r;
}

// --camera NAME or --path NAME that the scene does not have: the names it has.
SceneError unknownName(const std::string& option, const std::string& what, const std::string& name,
                       const std::string& block, const std::vector<std::string>& names)
{
    return commandLineError(option, "the scene has no " + what + " '" + name + "' in " + block +
                                        (names.empty() ? std::string(" (it names none)") : "; it has " + join(names, ", ")));
}

// --camera NAME and --path NAME, checked against the scene's output.cameras and output.paths.
void applyCamera(const Scene& scene, const std::string& name, FrameRequest& base)
{
    if (name.empty()) return;
    const auto camera = namedCamera(scene, name);
    if (!camera) throw unknownName("--camera", "camera", name, "output.cameras", cameraNames(scene));
    base.camera = *camera;
}

std::optional<CameraPath> requestedPath(const Scene& scene, const std::string& name)
{
    if (name.empty()) return std::nullopt;
    auto path = namedPath(scene, name);
    if (!path) throw unknownName("--path", "camera path", name, "output.paths", pathNames(scene));
    return path;
}

}  // namespace

int renderCommand(const SceneOptions& sceneOptions, const RenderOptions& options)
{
    const fs::path output = options.output;
    const bool video = isVideoFile(output);
    if (output.extension() != ".png" && output.extension() != ".exr" && !video)
        throw commandLineError("-o", "write a .png or .exr, or a video (.mp4, .webm, .mkv, .gif), not '" + options.output + "'");
    if (!(options.fps > 0 && options.fps <= 240)) throw commandLineError("--fps", "expected a frame rate in (0, 240]");
    checkOutputFolder(output, "-o");
    auto s = Session::open(sceneOptions);
    const std::string view = outputView(s->scene, options.view);
    FrameRequest base = outputRequest(s->scene);
    if (!options.size.empty()) base.size = parseSize(options.size);
    if (!options.camera.empty() && !options.path.empty())
        throw commandLineError("--camera", "give --camera (one view) or --path (a camera path), not both");
    applyCamera(s->scene, options.camera, base);
    const auto path = requestedPath(s->scene, options.path);
    const std::vector<NumberedRequest> frames = frameSequence(base, options, path);
    // Before any GL work: the window's context is then the one every node uses.
    std::shared_ptr<GpuContext> window;
    if (options.window) window = GpuContext::openWindow(base.size.x, base.size.y, "mgr: " + s->scene.path);
    s->evaluate({splitReference(view).first});
    const auto source = std::dynamic_pointer_cast<const FrameSource>(s->evaluator->value(view));
    const auto render = [&](const NumberedRequest& f) {
        const Frame frame = source->render(onPath(f, path, source->bounds()));
        if (window) window->present(frame);
        return frame;
    };
    if (video) {
        writeVideo(output, base.size, options.fps, static_cast<int>(frames.size()), [&](int k) { return render(frames[k]); });
        std::cout << "wrote " << output.string() << " (" << frames.size() << " frames, " << base.size.x << " x " << base.size.y << ")\n";
        return 0;
    }
    if (options.frames.empty() && !path && frames.size() == 1) {
        writeFrame(render(frames[0]), output);
        std::cout << "wrote " << output.string() << " (" << base.size.x << " x " << base.size.y << ")\n";
        return 0;
    }
    for (const auto& f : frames) writeFrame(render(f), numbered(output, f.number));
    std::cout << "wrote " << numbered(output, frames.front().number).string() << " .. "
              << numbered(output, frames.back().number).string() << "\n";
    return 0;
}

int benchCommand(const SceneOptions& sceneOptions, const BenchOptions& options)
{
    using Clock = std::chrono::steady_clock;
    auto ms = [](Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double, std::milli>(b - a).count(); };
    const auto t0 = Clock::now();
    auto s = Session::open(sceneOptions);
    const std::string view = outputView(s->scene, options.view);
    FrameRequest base = outputRequest(s->scene);
    if (!options.size.empty()) base.size = parseSize(options.size);
    if (options.frames < 1) throw commandLineError("--frames", "needs at least 1 frame");
    if (options.time > 1) throw commandLineError("--time", "expected a time in [0, 1]");
    if (options.time >= 0) base.time = options.time;
    const auto path = requestedPath(s->scene, options.path);
    const auto t1 = Clock::now();
    s->evaluator->evaluate(s->scene, s->graph, {splitReference(view).first});
    const auto source = std::dynamic_pointer_cast<const FrameSource>(s->evaluator->value(view));
    const auto t2 = Clock::now();
    const Frame first = source->render(base);  // warm-up: first use of textures and program
    const auto t3 = Clock::now();
    if (!options.save.empty()) writeFrame(first, options.save);
    const auto t4 = Clock::now();
    for (int f = 0; f < options.frames; ++f) {
        FrameRequest r = base;
        r.camera.azimuth = base.camera.azimuth + 360.0 * f / options.frames;
        if (options.time < 0) r.time = static_cast<double>(f) / options.frames;  // dynamic: a new time every frame
        if (path) {  // along the path instead: its cameras, and its time where its keys set one
            const PathSample sample = sampleCameraPath(*path, options.frames > 1 ? f / (options.frames - 1.0) : 0.0, source->bounds());
            r.camera = sample.camera;
            if (sample.time && options.time < 0) r.time = *sample.time;
        }
        source->render(r);  // reads the pixels back: the GPU work is done when it returns
    }
    const double total = ms(t4, Clock::now());
    const auto gpu = s->evaluator->gpuProvider()();
    const std::string renderer = gpu->gl().renderer();
    const double fps = 1000.0 * options.frames / total;
    if (options.json) {
        std::printf("{\"renderer\": \"mgr %s\", \"gl_renderer\": \"%s\", \"view\": \"%s\", \"frames\": %d, \"fps\": %.3f, "
                    "\"ms_per_frame\": %.2f, \"first_frame_ms\": %.1f, \"load_ms\": %.1f, \"build_ms\": %.1f, "
                    "\"size\": [%d, %d], \"programs_compiled\": %d, \"compile_ms\": %.1f}\n",
                    MGR_VERSION, renderer.c_str(), view.c_str(), options.frames, fps,
                    total / options.frames, ms(t2, t3), ms(t0, t1), ms(t1, t2), base.size.x, base.size.y,
                    gpu->programsCompiled(), gpu->compileMs());
    } else {
        std::printf("%s: %d frames at %d x %d on %s\n  %.2f fps, %.1f ms per frame (first frame %.1f ms)\n"
                    "  load %.1f ms, evaluate (data, programs, occupancy) %.1f ms; %d programs compiled in %.1f ms\n",
                    view.c_str(), options.frames, base.size.x, base.size.y, renderer.c_str(), fps,
                    total / options.frames, ms(t2, t3), ms(t0, t1), ms(t1, t2), gpu->programsCompiled(), gpu->compileMs());
    }
    return 0;
}

int glslCommand(const SceneOptions& sceneOptions, const std::string& node)
{
    auto s = Session::open(sceneOptions);
    s->evaluator->dryRun(s->scene, s->graph);  // the fragments, without data
    int printed = 0;
    for (const auto& n : s->scene.nodes) {
        if (!n.def->glsl || (!node.empty() && n.id != node)) continue;
        NodeContext c(s->scene, n, s->schemas, s->evaluator->dryInputs(s->graph, n.id));
        std::cout << "// ---- node '" << n.id << "' (" << n.type << ")\n" << n.def->glsl(c);
        ++printed;
    }
    if (printed == 0)
        throw SceneError({s->scene.path, 0, 0}, node, "", node.empty() ? "the scene has no compositor" : "is not a compositor");
    return 0;
}

int fragmentSchemasCommand(const std::string& dir)
{
    fs::create_directories(dir);
    for (const auto& entry : fs::directory_iterator(shaderDir() / "fragments")) {
        if (entry.path().extension() != ".glsl") continue;
        try {
            const auto def = cachedFragment(entry.path());
            writeFileAtomically(fs::path(dir) / (def->name + ".schema.json"), fragmentSchema(*def, true).dump(2) + "\n");
            std::cout << "wrote " << (fs::path(dir) / (def->name + ".schema.json")).string() << "\n";
        } catch (const IoError& e) {
            throw SceneError({entry.path().string(), 0, 0}, "", "", e.what());
        }
    }
    return 0;
}

int schemaCommand(const std::string& output)
{
    const std::string text = editorSchema().dump(1) + "\n";
    if (output.empty()) {
        std::cout << text;
        return 0;
    }
    checkOutputFolder(output, "-o");
    writeFileAtomically(output, text);
    std::cout << "wrote " << output << "\n";
    return 0;
}

int compareCommand(const std::string& a, const std::string& b, std::optional<double> minSsim)
{
    ImageDifference d;
    try {
        d = compareFrames(readFrame(a), readFrame(b));
    } catch (const IoError& e) {
        throw commandLineError("", e.what());
    }
    std::printf("ssim %.4f  mean error %.4f  differing pixels %.2f%%\n", d.ssim, d.meanError, 100.0 * d.differing);
    if (minSsim && d.ssim < *minSsim) {
        std::fprintf(stderr, "mgr compare: ssim %.4f is below --min-ssim %.4f\n", d.ssim, *minSsim);
        return 1;
    }
    return 0;
}

}  // namespace mgr::cli
