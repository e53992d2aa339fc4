// mgr: the command line (DESIGN.md "Command line"). Exit codes: 0 ok, 2 bad input, 1 failure.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <iostream>
#include <optional>

#include "runtime/base/limits.h"
#include "runtime/base/text.h"
#include "tools/cli/commands.h"
#include "tools/cli/render_commands.h"
#include "tools/viewer/viewer.h"

using namespace mgr::cli;

namespace {

void addSceneOptions(CLI::App* command, SceneOptions& options)
{
    command->add_option("--set", options.overrides, "Override a parameter: node.param=value (YAML syntax)")
        ->take_all()
        ->allow_extra_args(false);
    command->add_option("--cache", options.cacheDir, "Disk cache folder (default $XDG_CACHE_HOME/mgr)");
    command->add_flag("--no-cache", options.noCache, "Do not read or write the disk cache");
}

// The option names a command takes (long and short), and whether it takes positionals.
std::string optionWords(const CLI::App& command)
{
    std::vector<std::string> words;
    for (const CLI::Option* o : command.get_options()) {
        for (const auto& n : o->get_lnames()) words.push_back("--" + n);
        for (const auto& n : o->get_snames()) words.push_back("-" + n);
    }
    return mgr::join(words, " ");
}

// A bash completion function for `mgr`, from the commands and options defined above: commands
// first, then each command's options; files elsewhere.
std::string bashCompletion(const CLI::App& app)
{
    std::vector<std::string> names;
    std::string cases;
    for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
        names.push_back(sub->get_name());
        cases += "    " + sub->get_name() + ") opts=\"" + optionWords(*sub) + "\" ;;\n";
    }
    return "# bash completion for mgr, made by `mgr completion bash`: eval \"$(mgr completion bash)\"\n"
           "_mgr() {\n"
           "  local cur=${COMP_WORDS[COMP_CWORD]} opts\n"
           "  if [ \"$COMP_CWORD\" -eq 1 ]; then\n"
           "    COMPREPLY=($(compgen -W \"" + mgr::join(names, " ") + " " + optionWords(app) + "\" -- \"$cur\"))\n"
           "    return\n"
           "  fi\n"
           "  case \"${COMP_WORDS[1]}\" in\n" + cases +
           "    *) opts=\"\" ;;\n"
           "  esac\n"
           "  if [[ $cur == -* ]]; then COMPREPLY=($(compgen -W \"$opts\" -- \"$cur\")); else COMPREPLY=($(compgen -f -- \"$cur\")); fi\n"
           "}\n"
           "complete -o filenames -F _mgr mgr\n";
}

}  // namespace

int main(int argc, char** argv)
{
    CLI::App app{"MGR: model-guided rendering of medical images, from YAML scene graphs."};
    app.set_version_flag("--version", std::string("mgr ") + MGR_VERSION);
    app.require_subcommand(1);
    std::string maxMemory;
    app.add_option("--max-memory", maxMemory,
                   "Largest buffer a file may make MGR allocate, e.g. 512M, 4G (default: $MGR_MAX_MEMORY, else half the memory)");

    SceneOptions options;
    std::vector<std::string> scenes;
    auto* validate = app.add_subcommand("validate", "Check scenes: schema, references, port types, cycles, files");
    validate->add_option("scenes", scenes, "Scene files")->required();
    addSceneOptions(validate, options);

    std::string file;
    InfoOptions infoOptions;
    auto* info = app.add_subcommand("info", "Describe a volume, label table, 2D image, or a scene's evaluated nodes");
    info->add_option("file", file, "Image file, DICOM folder or DICOMDIR, label table (.txt, .lut) or scene (.yaml)")->required();
    info->add_flag("--dot", infoOptions.dot, "For a scene: print its graph in Graphviz format");
    info->add_flag("--labels", infoOptions.labels, "For an integer volume: count each label value");
    info->add_option("--table", infoOptions.table, "Label table naming those values (implies --labels)");
    info->add_option("--series", infoOptions.series, "For a DICOM folder or DICOMDIR: the series to describe (UID, description or number)");
    addSceneOptions(info, options);

    std::string node, at;
    auto* probe = app.add_subcommand("probe", "Print a node's value at a world point (mm)");
    probe->add_option("scene", options.scene, "Scene file")->required();
    probe->add_option("--node", node, "Node id, or id.port")->required();
    bool ras = false;
    probe->add_option("--at", at, "World point X,Y,Z in mm, LPS (MGR's, ITK's, DICOM's) unless --ras")->required();
    probe->add_flag("--ras", ras, "--at is in RAS, 3D Slicer's world (x and y negated from LPS)");
    addSceneOptions(probe, options);

    std::string output;
    auto* exportCmd = app.add_subcommand("export", "Write a node's output to a file: volumes .nrrd .nii.gz .mha, images .png .exr, meshes .ply .stl .obj .gltf .glb");
    exportCmd->add_option("scene", options.scene, "Scene file")->required();
    exportCmd->add_option("--node", node, "Node id, or id.port")->required();
    exportCmd->add_option("-o,--output", output, "Output file")->required();
    addSceneOptions(exportCmd, options);

    RenderOptions renderOptions;
    auto* render = app.add_subcommand("render", "Render the scene headless to a PNG or EXR");
    render->add_option("scene", options.scene, "Scene file")->required();
    render->add_option("-o,--output", renderOptions.output, "Output file: .png or .exr, or a video of the frames (.mp4, .webm, .mkv, .gif; needs ffmpeg)")->required();
    render->add_option("--size", renderOptions.size, "Image size WxH (default: the scene's output.size)");
    render->add_option("--frames", renderOptions.frames, "A:B[:STEP]: an orbit of frames to OUT_NNNN.png");
    render->add_option("--time", renderOptions.time, "T, or A:B:STEP: the animation time in [0, 1], or a sweep of it from A to B with the camera fixed, to OUT_NNNN.png");
    render->add_option("--fps", renderOptions.fps, "Frames per second of a video output (default 25)");
    render->add_option("--view", renderOptions.view, "The compositor to render (default: output.view, else the last)");
    render->add_flag("--window", renderOptions.window, "Also show each frame in a window (needs a display)");
    render->add_option("--camera", renderOptions.camera, "A named camera of the scene's output.cameras");
    render->add_option("--path", renderOptions.path, "A camera path of the scene's output.paths: its frames to OUT_NNNN.png or a video (--frames A:B picks some)");
    addSceneOptions(render, options);

    BenchOptions benchOptions;
    auto* bench = app.add_subcommand("bench", "Frames per second of an orbit, and how long the scene takes to build");
    bench->add_option("scene", options.scene, "Scene file")->required();
    bench->add_option("--frames", benchOptions.frames, "Frames of the orbit (default 60)");
    bench->add_option("--size", benchOptions.size, "Image size WxH (default: the scene's output.size)");
    bench->add_option("--view", benchOptions.view, "The compositor (default: output.view, else the last)");
    bench->add_option("--save", benchOptions.save, "Also write the first frame to this PNG or EXR");
    bench->add_option("--time", benchOptions.time, "The animation time of every frame, in [0, 1] (default: going 0 to 1 along the orbit)");
    bench->add_flag("--json", benchOptions.json, "One JSON line instead of text");
    bench->add_option("--path", benchOptions.path, "Frames along this camera path of output.paths instead of the orbit");
    addSceneOptions(bench, options);

    mgr::viewer::ViewOptions viewOptions;
    auto* view = app.add_subcommand("view", "Open the scene in a window with panels; reloads on every edit of its files");
    view->add_option("scene", options.scene, "Scene file")->required();
    view->add_option("--size", viewOptions.size, "Picture size WxH; the panels' column is added beside it (default 800x600)");
    view->add_option("--view", viewOptions.view, "The compositor to show (default: output.view, else the last)");
    view->add_option("--frames", viewOptions.frames, "Draw N frames, then exit");
    view->add_option("--screenshot", viewOptions.screenshot, "With --frames: write the last frame to this PNG or EXR");
    view->add_option("--script", viewOptions.script, "Run timed actions from this YAML file, then exit");
    view->add_option("--budget", viewOptions.budgetMs, "Frame time to aim for while dragging, ms (default 50)");
    view->add_option("--series", viewOptions.series, "For a DICOM folder or DICOMDIR: the series to show (UID, description or number)");
    addSceneOptions(view, options);

    auto* glsl = app.add_subcommand("glsl", "Print the GLSL each compositor generates");
    glsl->add_option("scene", options.scene, "Scene file")->required();
    glsl->add_option("--node", node, "Only this compositor");
    addSceneOptions(glsl, options);

    std::string schemaDir;
    auto* schemas = app.add_subcommand("fragment-schemas", "Write the schema of every built-in fragment (for editors and CI)");
    schemas->add_option("dir", schemaDir, "Output folder, normally schemas/fragments")->required();

    std::string schemaOut;
    auto* schema = app.add_subcommand("schema", "Print one JSON Schema of scenes with every node type's parameters (for editors: a YAML language server)");
    schema->add_option("-o,--output", schemaOut, "Write it to this file instead (schemas/editor.schema.json in the repository)");

    std::string imageA, imageB;
    std::optional<double> minSsim;
    auto* compare = app.add_subcommand("compare", "Compare two images: SSIM (Wang et al.: 11 x 11 Gaussian window), mean error, differing pixels");
    compare->add_option("a", imageA, "First image")->required();
    compare->add_option("b", imageB, "Second image")->required();
    compare->add_option("--min-ssim", minSsim, "Exit 1 when the SSIM is below this (for CI)")->check(CLI::Range(-1.0, 1.0));

    std::string shell;
    auto* completion = app.add_subcommand("completion", "Print a shell completion script, made from these commands' definitions: eval \"$(mgr completion bash)\"");
    completion->add_option("shell", shell, "The shell (bash)")->required()->check(CLI::IsMember({"bash"}));

    // A command that is none of these: say which one was meant.
    if (argc > 1 && argv[1][0] != '-') {
        std::vector<std::string> names;
        for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) names.push_back(sub->get_name());
        if (std::find(names.begin(), names.end(), argv[1]) == names.end()) {
            std::cerr << "mgr: '" << argv[1] << "' is not a command" << mgr::didYouMean(argv[1], names) << "; the commands are "
                      << mgr::join(names, ", ") << " (mgr --help)\n";
            return 2;
        }
    }
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int code = app.exit(e);
        return code == 0 ? 0 : 2;
    }
    if (!maxMemory.empty()) {
        const auto bytes = mgr::parseByteSize(maxMemory);
        if (!bytes || *bytes == 0) {
            std::cerr << "--max-memory: expected a size such as 512M or 4G, got '" << maxMemory << "'\n";
            return 2;
        }
        mgr::setMemoryBudget(*bytes);
    }
    if (*validate) return validateCommand(scenes, options);
    if (*completion) {
        std::cout << bashCompletion(app);
        return 0;
    }
    return guarded([&] {
        if (*info) return infoCommand(file, options, infoOptions);
        if (*probe) return probeCommand(options, node, at, ras);
        if (*render) return renderCommand(options, renderOptions);
        if (*bench) return benchCommand(options, benchOptions);
        if (*glsl) return glslCommand(options, node);
        if (*view) return mgr::viewer::viewCommand(options, viewOptions);
        if (*schemas) return fragmentSchemasCommand(schemaDir);
        if (*schema) return schemaCommand(schemaOut);
        if (*compare) return compareCommand(imageA, imageB, minSsim);
        return exportCommand(options, node, output);
    });
}
