#include "runtime/glsl/program_builder.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <functional>
#include <optional>
#include <sstream>

#include "runtime/base/paths.h"
#include "runtime/engine/value_type.h"
#include "runtime/base/text.h"
#include "runtime/engine/yaml_json.h"

namespace mgr {

namespace fs = std::filesystem;

fs::path shaderDir() { return resourceDir() / "shaders"; }

std::vector<fs::path> valueTypeDeclarations()
{
    std::vector<fs::path> files;
    for (const ValueTypeDef* def : ValueTypeRegistry::instance().all()) {
        if (!def->gpu) continue;
        const fs::path file = def->gpu->glsl.is_absolute() ? def->gpu->glsl : shaderDir() / def->gpu->glsl;
        if (std::find(files.begin(), files.end(), file) == files.end()) files.push_back(file);
    }
    return files;
}

namespace {

// "#pragma mgr_stage(NAME)", alone on its line: NAME; else nullopt.
std::optional<std::string> stagePragma(const std::string& line)
{
    std::string_view rest = trim(line);
    if (rest.rfind("#pragma", 0) != 0) return std::nullopt;
    rest = trim(rest.substr(7));
    if (rest.rfind("mgr_stage(", 0) != 0 || rest.back() != ')') return std::nullopt;
    const std::string_view name = rest.substr(10, rest.size() - 11);
    if (!isWord(name)) return std::nullopt;
    return std::string(name);
}

// Mesa ignores the source-string number of `#line n k` in its messages ("0:12(5): error"), so
// the source is also encoded in the line number itself: k * kLineStride + n. Every driver
// reports that number back, and mapShaderError decodes it.
constexpr int kLineStride = 100000;

// Emits GLSL one declaration or call per line, with #line bookkeeping.
class GlslWriter {
public:
    void line(const std::string& text) { out_ << text << '\n'; }
    void lineDirective(int line, int source) { out_ << "#line " << source * kLineStride + line << ' ' << source << '\n'; }
    int source(LineSource s)
    {
        sources_.push_back(std::move(s));
        return static_cast<int>(sources_.size()) - 1;
    }
    std::string text() const { return out_.str(); }
    std::vector<LineSource> takeSources() { return std::move(sources_); }

private:
    std::ostringstream out_;
    std::vector<LineSource> sources_;
};

// GLSL names per program: one per (kind, node, port), unique, never reserved ("gl_", "__").
class Names {
public:
    std::string get(const std::string& prefix, const std::string& a, const std::string& b = "")
    {
        const std::string key = prefix + "\x1f" + a + "\x1f" + b;
        if (auto it = byKey_.find(key); it != byKey_.end()) return it->second;
        std::string name = prefix + "_" + a + (b.empty() ? "" : "_" + b);
        for (size_t at; (at = name.find("__")) != std::string::npos;) name.replace(at, 2, "_x");
        std::replace(name.begin(), name.end(), '.', '_');
        std::string unique = name;
        for (int n = 2; used_.count(unique); ++n) unique = name + "_" + std::to_string(n);
        used_.insert(unique);
        return byKey_[key] = unique;
    }

private:
    std::map<std::string, std::string> byKey_;
    std::set<std::string> used_;
};

using Instance = std::shared_ptr<const FragmentValue>;

// Every fragment the sinks reach, producers before consumers, then by stage and `order`.
std::vector<Instance> orderedFragments(const std::map<std::string, SinkBinding>& sinks)
{
    std::vector<Instance> found;
    std::map<const FragmentValue*, std::set<const FragmentValue*>> dependsOn;
    std::vector<Instance> stack;
    for (const auto& [name, sink] : sinks) stack.push_back(sink.fragment);
    while (!stack.empty()) {
        Instance f = stack.back();
        stack.pop_back();
        if (dependsOn.count(f.get())) continue;
        found.push_back(f);
        auto& deps = dependsOn[f.get()];
        for (const auto& [input, b] : f->inputs)
            if (b.fragment) {
                deps.insert(b.fragment.get());
                stack.push_back(b.fragment);
            }
    }
    // Kahn's algorithm with (stage, order, node id) as the priority: deterministic.
    auto key = [](const Instance& f) { return std::make_tuple(static_cast<int>(f->def->stage), f->def->order, f->nodeId); };
    std::vector<Instance> ordered;
    std::set<const FragmentValue*> done;
    while (ordered.size() < found.size()) {
        const Instance* best = nullptr;
        for (const Instance& f : found) {
            if (done.count(f.get())) continue;
            const auto& deps = dependsOn[f.get()];
            if (!std::all_of(deps.begin(), deps.end(), [&](auto* d) { return done.count(d) > 0; })) continue;
            if (!best || key(f) < key(*best)) best = &f;
        }
        done.insert(best->get());
        ordered.push_back(*best);
    }
    return ordered;
}

SceneError fragmentError(const FragmentValue& f, const std::string& field, const std::string& message)
{
    return SceneError(f.mark, f.nodeId, field, message);
}

struct Builder {
    const ProgramRequest& request;
    const TemplateDef& tmpl;
    std::vector<Instance> fragments;
    GlslWriter w;
    Names names;
    GeneratedProgram program;
    std::map<std::string, int> samplerIndex;  // by reference

    std::string valueName(const FragmentValue& f, const std::string& port) { return names.get("v", f.nodeId, port); }

    std::string stageList() const
    {
        std::vector<std::string> names;
        for (Stage s : tmpl.stages) names.push_back(stageName(s));
        return join(names, ", ");
    }

    void checkStages()
    {
        for (const Instance& f : fragments)
            if (std::find(tmpl.stages.begin(), tmpl.stages.end(), f->def->stage) == tmpl.stages.end())
                throw fragmentError(*f, "", std::string("is a ") + stageName(f->def->stage) + " fragment (" +
                                                f->def->file.filename().string() + "); " + tmpl.file.filename().string() +
                                                " runs " + stageList() + kindHint(f->def->stage));
        for (const Instance& f : fragments)
            for (const auto& [input, b] : f->inputs) {
                if (b.fragment && b.fragment->def->stage > f->def->stage)
                    throw fragmentError(*f, "inputs." + input,
                                        "comes from '" + b.fragment->nodeId + "' (" + stageName(b.fragment->def->stage) +
                                            " stage), which runs after this " + stageName(f->def->stage) + " fragment");
                if (!b.builtin.empty() && !tmpl.builtins.count(b.builtin))
                    throw fragmentError(*f, "inputs." + input,
                                        "builtin '" + b.builtin + "' is not offered by " + tmpl.file.filename().string() +
                                            builtinHint(b.builtin));
            }
        for (const auto& [name, sink] : request.sinks) {
            const TemplateDef::Sink* s = tmpl.sink(name);
            if (s && sink.fragment->def->stage > s->after)
                throw SceneError(request.compositorMark, request.compositorId, sink.field,
                                 "'" + sink.fragment->nodeId + "' is a " + stageName(sink.fragment->def->stage) +
                                     " fragment; " + name + " is read after the " + stageName(s->after) + " stage");
        }
    }

    // "; the templates of X or Y nodes run it: give the fragment to one" for what others offer.
    static std::string elsewhere(const std::function<bool(const TemplateDef&)>& offers, const std::string& what)
    {
        std::vector<fs::path> files;
        std::error_code ec;
        for (const auto& entry : fs::directory_iterator(shaderDir() / "compositors", ec))
            if (entry.path().extension() == ".glsl" && entry.path().string().find(".vert.") == std::string::npos) files.push_back(entry.path());
        std::sort(files.begin(), files.end());
        std::vector<std::string> nodes;
        for (const fs::path& file : files) {
            TemplateDef other;
            try {
                other = TemplateDef::load(file);
            } catch (const std::exception&) {
                continue;  // not a template (a plain shader)
            }
            if (offers(other)) nodes.insert(nodes.end(), other.nodes.begin(), other.nodes.end());
        }
        if (nodes.empty()) return "";
        return "; " + join(nodes, " and ") + " nodes " + what + ": give the fragment to one of those";
    }

    std::string kindHint(Stage stage) const
    {
        return elsewhere([&](const TemplateDef& t) { return std::find(t.stages.begin(), t.stages.end(), stage) != t.stages.end(); },
                         std::string("run ") + stageName(stage) + " fragments");
    }

    std::string builtinHint(const std::string& builtin) const
    {
        std::string offered;
        for (const auto& [name, type] : tmpl.builtins) offered += (offered.empty() ? "" : ", ") + name;
        return " (it offers " + offered + ")" +
               elsewhere([&](const TemplateDef& t) { return t.builtins.count(builtin) > 0; }, "offer '" + builtin + "'");
    }

    void declareFile(const fs::path& file)
    {
        w.lineDirective(1, w.source({file.string(), request.compositorId, request.compositorMark, false}));
        w.line(readFile(file));
    }

    // Every value type's info struct (libraries take them too), then the libraries fragments ask for.
    void declareLibraries()
    {
        for (const fs::path& file : valueTypeDeclarations()) declareFile(file);
        std::vector<std::string> libs = tmpl.libraries;
        for (const Instance& f : fragments)
            for (const auto& lib : f->def->libraries)
                if (std::find(libs.begin(), libs.end(), lib) == libs.end()) libs.push_back(lib);
        for (const auto& lib : libs) {
            const fs::path file = shaderDir() / "lib" / (lib + ".glsl");
            if (!fs::exists(file)) throw RuntimeError("shader library '" + lib + "' not found: " + file.string());
            declareFile(file);
        }
    }

    void declareUniforms()
    {
        for (const Instance& f : fragments) {
            for (const auto& p : f->def->params) {
                const std::string name = names.get("u", f->nodeId, p.name);
                w.line("uniform " + p.glslType() + " " + name + ";");
                program.uniforms.push_back({name, p.glslType(), f->params.at(p.name)});
            }
            for (const auto& [input, b] : f->inputs) {
                if (b.reference.empty() || samplerIndex.count(b.reference)) continue;
                const std::string type = f->def->input(input)->type;
                SamplerSetting s{names.get("t", b.reference), names.get("i", b.reference), type, b.reference, b.data};
                if (!samplerFor(type).empty()) w.line("uniform " + samplerFor(type) + " " + s.sampler + ";");
                w.line("uniform " + infoStructFor(type) + " " + s.info + ";");
                samplerIndex[b.reference] = static_cast<int>(program.samplers.size());
                program.samplers.push_back(s);
            }
        }
    }

    void defineFunctions()
    {
        std::set<std::string> defined;  // by file: two nodes of one fragment share its function
        for (const Instance& f : fragments) {
            const std::string key = f->def->file.string() + "\x1f" + f->def->body;
            if (defined.count(key)) continue;
            defined.insert(key);
            const bool inlineSource = f->sourceMark.line > 0;
            const std::string file = inlineSource ? f->scenePath : f->def->file.string();
            const int first = inlineSource ? f->sourceMark.line + f->def->bodyLine - 1 : f->def->bodyLine;
            w.lineDirective(first, w.source({file, f->nodeId, f->mark, false}));
            w.line(f->def->body);
        }
    }

    std::vector<std::string> arguments(const FragmentValue& f)
    {
        std::vector<std::string> args;
        for (const auto& in : f.def->inputs) {
            const FragmentBinding& b = f.inputs.at(in.name);
            if (b.fragment) args.push_back(valueName(*b.fragment, b.port));
            else if (!b.reference.empty()) {
                const SamplerSetting& s = program.samplers[static_cast<size_t>(samplerIndex.at(b.reference))];
                if (!samplerFor(s.type).empty()) args.push_back(s.sampler);
                args.push_back(s.info);
            } else
                args.push_back("ray_" + b.builtin);
        }
        for (const auto& p : f.def->params) args.push_back(names.get("u", f.nodeId, p.name));
        for (const auto& o : f.def->outputs) args.push_back(valueName(f, o.name));
        return args;
    }

    // A fragment with an `outside` is called under the region switch when its regions are judged
    // at the ray's own point: its position input is the builtin, and no warp moves that point.
    bool regionBounded(const FragmentValue& f) const
    {
        if (!request.regions || tmpl.regionSwitch.empty() || f.def->outside.empty() || request.sinks.count("position")) return false;
        for (const auto& in : f.def->inputs)
            if (in.builtin == "position" && f.inputs.at(in.name).builtin != "position") return false;
        if (const auto& r = f.def->region; r && !r->cap.empty())
            return f.inputs.at(r->cap).builtin == "cut_normal" && (r->unless.empty() || !f.params.at(r->unless).get<bool>());
        return true;
    }

    void findBounded()
    {
        for (const Instance& f : fragments)
            if (regionBounded(*f)) {
                program.bounded.push_back(f);
                program.capBounded = program.capBounded || (f->def->region && !f->def->region->cap.empty());
            }
    }

    bool isBounded(const FragmentValue& f) const
    {
        return std::any_of(program.bounded.begin(), program.bounded.end(), [&](const Instance& b) { return b.get() == &f; });
    }

    // What an `outside` output is given: the value its input is wired to, or its type's zero.
    std::string outsideValue(const FragmentValue& f, const std::string& output, const std::string& input)
    {
        if (input == "0") return f.def->output(output)->type + "(0)";
        const FragmentBinding& b = f.inputs.at(input);
        return b.fragment ? valueName(*b.fragment, b.port) : "ray_" + b.builtin;
    }

    void emitCall(const FragmentValue& f)
    {
        const std::string call = f.def->functionName() + "(" + join(arguments(f), ", ") + ");";
        if (!isBounded(f)) {
            w.line(call);
            return;
        }
        w.line("if (" + tmpl.regionSwitch + ") " + call);
        std::string outside;
        for (const auto& [output, input] : f.def->outside) outside += valueName(f, output) + " = " + outsideValue(f, output, input) + "; ";
        w.line("else { " + outside + "}");
    }

    void emitStage(Stage stage, int resumeLine, int templateSource)
    {
        for (const Instance& f : fragments) {
            if (f->def->stage != stage) continue;
            w.lineDirective(std::max(1, f->mark.line), w.source({f->scenePath, f->nodeId, f->mark, true}));
            for (const auto& o : f->def->outputs) w.line(o.type + " " + valueName(*f, o.name) + ";");
            emitCall(*f);
            program.fragments.push_back(f->nodeId);
        }
        for (const auto& [name, sink] : request.sinks) {
            const TemplateDef::Sink* s = tmpl.sink(name);
            if (!s || s->after != stage) continue;
            w.line("ray_" + name + " = " + valueName(*sink.fragment, sink.port) + ";");
            program.sinks.insert(name);
        }
        w.lineDirective(resumeLine, templateSource);
    }

    void writeTemplate()
    {
        const int source = w.source({tmpl.file.string(), request.compositorId, request.compositorMark, false});
        std::istringstream lines(tmpl.text);
        std::string line;
        for (int n = tmpl.textLine; std::getline(lines, line); ++n) {
            if (n == tmpl.textLine) {  // a template's first line is its GLSL version
                w.line(line);
                for (const auto& d : request.defines) w.line("#define " + d);
                for (const auto& [name, sink] : request.sinks) w.line("#define MGR_SINK_" + name + " 1");
                if (!program.bounded.empty()) w.line("#define MGR_REGIONS " + std::to_string(kMaxRegionBoxes));
                if (program.capBounded) w.line("#define MGR_REGION_CAPS 1");
                w.lineDirective(n + 1, source);
            } else if (line.find("#pragma mgr_declarations") != std::string::npos) {
                declareLibraries();
                declareUniforms();
                defineFunctions();
                w.lineDirective(n + 1, source);
            } else if (const auto name = stagePragma(line)) {
                const auto stage = stageFromName(*name);
                if (!stage) throw RuntimeError(tmpl.file.string() + ":" + std::to_string(n) + ": unknown stage");
                emitStage(*stage, n + 1, source);
            } else {
                w.line(line);
            }
        }
    }
};

}  // namespace

const TemplateDef::Sink* TemplateDef::sink(const std::string& name) const
{
    for (const auto& s : sinks)
        if (s.name == name) return &s;
    return nullptr;
}

TemplateDef TemplateDef::load(const fs::path& file)
{
    const std::string text = readFile(file);
    TemplateDef t;
    t.file = file;
    const size_t open = text.find("/*--- mgr-compositor");
    const size_t close = open == std::string::npos ? open : text.find("---*/", open);
    if (close == std::string::npos) throw RuntimeError(file.string() + ": no '/*--- mgr-compositor ... ---*/' header");
    const size_t headerStart = text.find('\n', open) + 1;
    const YAML::Node header = readYaml(text.substr(headerStart, close - headerStart), file.string(), lineOf(text, headerStart));
    // Builtins listed here, or the names of shared lists beside the compositor templates.
    const YAML::Node builtins = header["builtins"];
    auto addList = [&](const YAML::Node& list) {
        for (const auto& b : list) t.builtins[b.first.Scalar()] = b.second.Scalar();
    };
    auto addShared = [&](const std::string& name) {
        if (t.builtinSet.empty()) t.builtinSet = name;
        const fs::path shared = shaderDir() / "compositors" / (name + ".yaml");
        addList(readYaml(readFile(shared), shared.string()));
    };
    if (builtins.IsScalar()) addShared(builtins.Scalar());
    else if (builtins.IsSequence())
        for (const auto& name : builtins) addShared(name.Scalar());
    else addList(builtins);
    for (const auto& s : header["sinks"]) {
        const auto after = stageFromName(s.second["after"].Scalar());
        if (!after) throw RuntimeError(file.string() + ": sink '" + s.first.Scalar() + "' has an unknown stage");
        const std::string doc = s.second["doc"] ? s.second["doc"].Scalar() : std::string();
        t.sinks.push_back({s.first.Scalar(), s.second["type"].Scalar(), *after, doc});
    }
    for (const auto& n : header["nodes"]) t.nodes.push_back(n.Scalar());
    if (header["regions"]) t.regionSwitch = header["regions"].Scalar();
    for (const auto& n : header["requires"]) t.libraries.push_back(n.Scalar());
    for (const auto& n : header["needs"]) {
        if (!t.sink(n.Scalar())) throw RuntimeError(file.string() + ": 'needs' names '" + n.Scalar() + "', which is no sink");
        t.needs.push_back(n.Scalar());
    }
    // The template proper starts after the header; its first line must be the GLSL version.
    const size_t start = text.find('\n', close) + 1;
    t.text = text.substr(start);
    t.textLine = lineOf(text, start);
    std::istringstream lines(t.text);
    for (std::string line; std::getline(lines, line);)
        if (const auto name = stagePragma(line)) {
            const auto stage = stageFromName(*name);
            if (!stage) throw RuntimeError(file.string() + ": unknown stage '" + *name + "'");
            t.stages.push_back(*stage);
        }
    return t;
}

GeneratedProgram generateProgram(const ProgramRequest& request)
{
    Builder b{request, *request.compositorTemplate, orderedFragments(request.sinks), {}, {}, {}, {}};
    b.checkStages();
    b.findBounded();
    b.writeTemplate();
    b.program.source = b.w.text();
    b.program.sources = b.w.takeSources();
    return b.program;
}

namespace {
struct DriverMessage {
    int source = -1;
    int line = 0;
    std::string text;
};

// Mesa: "3:12(5): error: ..."; NVIDIA: "3(12) : error C1008: ...". The source and line, and the
// message from "error" on; nullopt for any other line.
std::optional<DriverMessage> driverError(const std::string& line)
{
    size_t at = 0;
    auto number = [&](int& out) {
        const size_t start = at;
        while (at < line.size() && std::isdigit(static_cast<unsigned char>(line[at])) && at - start < 9) ++at;
        if (at == start) return false;
        out = std::stoi(line.substr(start, at - start));
        return true;
    };
    auto literal = [&](std::string_view s) {
        if (line.compare(at, s.size(), s) != 0) return false;
        at += s.size();
        return true;
    };
    DriverMessage m{-1, 0, ""};
    int column = 0;
    if (!number(m.source)) return std::nullopt;
    const size_t afterSource = at;
    const bool mesa = literal(":") && number(m.line) && literal("(") && number(column) && literal("): ");
    if (!mesa) {
        at = afterSource;
        if (!(literal("(") && number(m.line) && literal(") : "))) return std::nullopt;
    }
    if (line.compare(at, 5, "error") != 0) return std::nullopt;
    m.text = line.substr(at);
    return m;
}

DriverMessage firstError(const std::string& log)
{
    std::istringstream lines(log);
    std::string line;
    DriverMessage fallback{-1, 0, ""};
    while (std::getline(lines, line)) {
        if (const auto m = driverError(line)) return *m;
        if (fallback.text.empty() && line.find("error") != std::string::npos) fallback.text = line;
    }
    if (fallback.text.empty()) fallback.text = log;
    return fallback;
}
}  // namespace

SceneError mapShaderError(const std::string& log, const GeneratedProgram& program, const ProgramRequest& request)
{
    DriverMessage m = firstError(log);
    if (m.line > 0) {
        m.source = m.line / kLineStride;
        m.line %= kLineStride;
    }
    if (m.source < 0 || static_cast<size_t>(m.source) >= program.sources.size())
        return SceneError(request.compositorMark, request.compositorId, "", "GLSL: " + m.text);
    const LineSource& s = program.sources[static_cast<size_t>(m.source)];
    if (s.glue) return SceneError(s.mark, s.nodeId, "", "generated call: " + m.text);
    const bool inScene = s.file == s.mark.path;
    if (inScene) return SceneError({s.file, m.line, 0}, s.nodeId, "source", m.text);
    return SceneError(s.mark, s.nodeId, "", fs::path(s.file).filename().string() + ":" + std::to_string(m.line) + ": " + m.text);
}

}  // namespace mgr
