// shader.surface: a mesh and the surface fragments that colour it, as one layer on the GPU.
#include <algorithm>
#include <cmath>

#include "nodes/compositor/compositor.h"
#include "nodes/compositor/surfaces.h"
#include "runtime/engine/node_context.h"
#include "runtime/glsl/fragment_value.h"
#include "runtime/model/volume.h"

namespace mgr {
namespace {

constexpr const char* kTemplate = "surface";

// The first fragment the sinks reach that reads the builtin, or nullptr.
const FragmentValue* readerOf(const ProgramRequest& request, const std::string& builtin)
{
    std::vector<const FragmentValue*> stack, seen;
    for (const auto& [name, sink] : request.sinks) stack.push_back(sink.fragment.get());
    while (!stack.empty()) {
        const FragmentValue* f = stack.back();
        stack.pop_back();
        if (std::find(seen.begin(), seen.end(), f) != seen.end()) continue;
        seen.push_back(f);
        for (const auto& [input, b] : f->inputs) {
            if (b.builtin == builtin) return f;
            if (b.fragment) stack.push_back(b.fragment.get());
        }
    }
    return nullptr;
}

// A fragment that reads (u, v, t) or medial positions the mesh does not have.
void checkAttributes(NodeContext& c, const ProgramRequest& request, const Mesh& mesh)
{
    const std::pair<const char*, bool> attributes[] = {{"uvt", !mesh.uvt.empty()}, {"medial", !mesh.medial.empty()}};
    for (const auto& [builtin, present] : attributes) {
        if (present) continue;
        if (const FragmentValue* f = readerOf(request, builtin))
            throw c.error("mesh", "'" + c.text("mesh") + "' has no " + (std::string(builtin) == "uvt" ? "(u, v, t)" : "medial positions") +
                                      ", which fragment '" + f->nodeId + "' (" + f->def->file.filename().string() +
                                      ") reads; give it a mesh that has them (shape.medial's surface, a BYU file with its -" +
                                      builtin + " sidecar)");
    }
}

void check(NodeContext& c) { compositor::compileDry(c, kTemplate, kTemplate, {}, surfaceVertexDefines(c)); }

std::string glsl(NodeContext& c) { return compositor::glsl(c, kTemplate); }

Outputs evaluate(NodeContext& c)
{
    const auto& mesh = c.inputAs<Mesh>("mesh");
    if (const auto problem = meshProblem(mesh)) throw c.error("mesh", "'" + c.text("mesh") + "': " + *problem);
    auto layer = makeLayer(c, kTemplate, c.input("mesh"));
    checkAttributes(c, layer->made->request, mesh);
    if (c.has("field")) {
        layer->field = layer->gpu->upload(c.input("field"));
        layer->fieldAmount = static_cast<float>(c.number("field_amount"));
        layer->fieldReach = std::abs(layer->fieldAmount) * static_cast<float>(c.inputAs<Field>("field").largest());
    }
    layer->onTop = c.flag("on_top");
    return {{"surface", layer}};
}

const NodeRegistration registration{NodeTypeDef{
    .name = "shader.surface",
    .doc = "A mesh shaded by surface fragments (attributes, shade, composite), with an opacity: a layer for compositors.",
    .inputs = {{"mesh", {Mesh::kType}, Arity::One}, {"field", {Field::kType}, Arity::Optional}},  // and the surface template's sinks
    .outputs = {{"surface", SurfaceLayer::kType, "the mesh on the GPU with its program and opacity"}},
    .fileParams = {},
    .cache = CachePolicy::Memory,
    .check = check,
    .evaluate = evaluate,
    .ports = [](const NodeSpec& node, const Scene&) { return compositor::ports(node, kTemplate); },
    .schema = [](const NodeSpec& node, const Scene&) { return compositor::schema(node, kTemplate); },
    .implicitFiles = [](const NodeSpec&, const Scene&) { return compositor::shaderFiles({"surface.glsl", "surface.vert.glsl", "surface_builtins.yaml"}); },
    .glsl = glsl,
}};

}  // namespace
}  // namespace mgr
