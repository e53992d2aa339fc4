// compositor.raycast: front-to-back ray casting with GLSL generated from its fragments.
#include <algorithm>
#include <cmath>
#include <map>
#include <optional>

#include "nodes/compositor/clipping.h"
#include "nodes/compositor/compositor.h"
#include "nodes/compositor/importance.h"
#include "nodes/compositor/surfaces.h"
#include "runtime/gl/context.h"
#include "runtime/gl/debug.h"
#include "runtime/engine/node_context.h"
#include "runtime/render/frame.h"
#include "runtime/render/program_state.h"
#include "runtime/base/text.h"
#include "runtime/model/box_tree.h"
#include "runtime/model/plane.h"
#include "runtime/model/volume.h"

namespace mgr {
namespace {

constexpr int kBrick = 2;   // voxels per occupancy brick edge: 2 measured faster than 4 and 8 (docs/rendering.md)
constexpr int kCoarse = 8;  // bricks per coarse block edge: rays cross empty air a block at a time

struct Settings {
    float step = 0.5f, unit = 1.0f, jitter = 1.0f, termination = 0.99f;
    int seed = 1, maxSteps = 16384;
};

// A warp on the position sink's chain: its field and the |amount| it scales it by.
struct WarpStep {
    const Field* field = nullptr;
    double amount = 0;
};

// Everything needed to draw, made once at evaluation; a frame only sets the camera.
class RaycastRenderer : public FrameSource {
public:
    compositor::Drawn drawn;
    SurfacePass surfaces;
    ImportancePass importance;
    Clipping clipping;
    int maxPeels = 0;                                // the program's MGR_SURFACES (0: no surfaces)
    bool skipEmpty = false;                          // empty-space skipping was asked for and is safe
    std::vector<Box> regions;                        // the region-bounded fragments' boxes (MGR_REGIONS)
    std::vector<WarpStep> warps;                     // the position sink's warps, each of known reach
    mutable std::shared_ptr<gl::Texture> occupancy;  // per brick, built at the first full frame
    mutable std::shared_ptr<gl::Texture> coarse;     // per block of kCoarse^3 bricks: any brick occupied
    glm::ivec3 bricks{1};
    Settings settings;
    mutable std::unique_ptr<gl::Framebuffer> target;  // kept between frames of one size

    std::string describe() const override
    {
        return "ray caster, " + std::to_string(drawn.made->generated.fragments.size()) + " fragments" +
               (skipEmpty ? ", empty-space skipping" : "") +
               (drawn.made->generated.bounded.empty() ? "" : ", " + std::to_string(regions.size()) + " region boxes") + (surfaces.empty() ? "" : ", " + surfaces.describe()) +
               (importance.empty() ? "" : ", " + importance.describe());
    }
    Bounds bounds() const override { return boundsOf(drawn.frame); }
    bool deferred() const override { return skipEmpty && !occupancy; }
    Frame render(const FrameRequest& request) const override;

private:
    void setFrameUniforms(const FrameRequest& request) const;
    unsigned bindSurfaces(const View& v, glm::ivec2 size, double time) const;
    void buildSkipping() const;
};

void RaycastRenderer::setFrameUniforms(const FrameRequest& request) const
{
    const gl::Program& program = *drawn.program;
    const GpuVolume* box = drawn.box.get();
    const View v = makeView(request.camera, bounds(), request.size);
    const glm::mat4 viewProjection = glm::mat4(v.projection * v.view);
    program.set("u_view_projection", viewProjection);
    program.set("u_inverse_view_projection", glm::inverse(viewProjection));
    program.set("u_eye", glm::vec3(v.eye));
    program.set("u_box_world_to_tex", box->worldToTex);
    program.set("u_step", settings.step * std::max(request.stepScale, 0.01f));
    program.set("u_unit", settings.unit);
    program.set("u_max_steps", settings.maxSteps);
    program.set("u_jitter", settings.jitter);
    program.set("u_seed", static_cast<unsigned>(settings.seed));
    program.set("u_termination", settings.termination);
    program.set("u_background", request.background);
    // A warp's reach holds for times in [0, 1]; beyond, the grid may miss what it moved.
    program.set("u_skip_empty", occupancy && (warps.empty() || std::abs(request.time) <= 1.0) ? 1 : 0);
    program.set("u_occupancy", 0);
    program.set("u_brick_scale", box->size / static_cast<float>(kBrick));
    program.set("u_bricks", glm::vec3(bricks));
    program.set("u_coarse", 1);
    program.set("u_coarse_blocks", glm::vec3((bricks + kCoarse - 1) / kCoarse));
    program.set("u_coarse_factor", static_cast<float>(kCoarse));
    clipping.apply(program);
    program.set("u_regions", static_cast<int>(regions.size()));
    for (size_t k = 0; k < regions.size(); ++k) {
        program.set("u_region_lo[" + std::to_string(k) + "]", glm::vec3(regions[k].lo));
        program.set("u_region_hi[" + std::to_string(k) + "]", glm::vec3(regions[k].hi));
    }
}

// Draws the surfaces and binds what they left from texture unit 2 on; the next free unit.
unsigned RaycastRenderer::bindSurfaces(const View& v, glm::ivec2 size, double time) const
{
    if (!maxPeels) return 2;
    surfaces.render(drawn.gpu->gl(), v, size, time, importance);
    return surfaces.bindTargets(*drawn.program, maxPeels, 2);
}

Frame RaycastRenderer::render(const FrameRequest& request) const
{
    gl::ScopedNode scope(drawn.nodeId);
    if (!request.draft && deferred()) buildSkipping();
    if (!target || target->size() != request.size)
        target = std::make_unique<gl::Framebuffer>(gl::FramebufferDesc{request.size, GL_RGBA32F, true});
    setFrameUniforms(request);
    const View v = makeView(request.camera, bounds(), request.size);
    if (!importance.empty()) importance.render(v, request.time);
    const unsigned firstFragmentUnit = bindSurfaces(v, request.size, request.time);
    if (occupancy) occupancy->bind(0);
    if (coarse) coarse->bind(1);
    drawn.bindFragments(firstFragmentUnit, request.time);
    importance.apply(*drawn.program, kContextRank);
    gl::draw(drawn.gpu->gl(), {.target = target.get(), .program = drawn.program.get(), .pipeline = {.depth = gl::Depth::Always}});
    if (surfaces.hasOnTop()) surfaces.drawOnTop(drawn.gpu->gl(), v, request.time, *target, importance);
    gl::checkErrors("rendering");
    return frameFrom(*target);
}

// The fragments reachable from a value, for checks over the whole closure.
void collect(const std::shared_ptr<const FragmentValue>& f, std::vector<const FragmentValue*>& out)
{
    if (std::find(out.begin(), out.end(), f.get()) != out.end()) return;
    out.push_back(f.get());
    for (const auto& [name, b] : f->inputs)
        if (b.fragment) collect(b.fragment, out);
}

// The position sink's warps, from the ray's point on, each with the field and amount its
// header's `reach` names: it moves a sample at most |amount| x |H| for times in [0, 1].
// Nothing when a warp there declares no reach; empty without warps.
std::optional<std::vector<WarpStep>> warpChain(const ProgramRequest& r)
{
    std::vector<WarpStep> chain;
    const auto sink = r.sinks.find("position");
    if (sink == r.sinks.end()) return chain;
    for (const FragmentValue* f = sink->second.fragment.get(); f;) {
        const FragmentDef& d = *f->def;
        const auto* field = d.reachField.empty() ? nullptr : dynamic_cast<const Field*>(f->inputs.at(d.reachField).data.get());
        if (!field) return std::nullopt;
        chain.insert(chain.begin(), WarpStep{field, std::abs(f->params.at(d.reachAmount).get<double>())});
        const FragmentValue* next = nullptr;
        for (const auto& in : d.inputs) {
            if (in.builtin != "position") continue;
            const FragmentBinding& b = f->inputs.at(in.name);
            if (!b.builtin.empty()) continue;  // the ray's own point: the chain ends
            if (!b.fragment) return std::nullopt;
            next = b.fragment.get();
        }
        f = next;
    }
    return chain;
}

// Opacity computed from the view, or samples moved by a warp of unknown reach, make a static
// grid unsafe.
bool occupancySafe(const ProgramRequest& r)
{
    if (!warpChain(r) || r.sinks.count("accumulated") || !r.sinks.count("color")) return false;
    std::vector<const FragmentValue*> all;
    for (const auto& [name, s] : r.sinks) collect(s.fragment, all);
    for (const FragmentValue* f : all)
        for (const auto& in : f->def->inputs)
            if (f->def->stage <= Stage::Classify && (in.builtin == "direction" || in.builtin == "eye" || in.builtin == "distance"))
                return false;
    return true;
}

// Blocks of kCoarse^3 bricks, occupied if any brick in them is.
std::shared_ptr<gl::Texture> coarsen(const std::vector<std::uint8_t>& keep, glm::ivec3 bricks)
{
    const glm::ivec3 blocks = (bricks + kCoarse - 1) / kCoarse;
    std::vector<std::uint8_t> any(static_cast<size_t>(blocks.x * blocks.y * blocks.z), 0);
    for (int k = 0; k < bricks.z; ++k)
        for (int j = 0; j < bricks.y; ++j)
            for (int i = 0; i < bricks.x; ++i)
                if (keep[static_cast<size_t>((k * bricks.y + j) * bricks.x + i)])
                    any[static_cast<size_t>(((k / kCoarse) * blocks.y + j / kCoarse) * blocks.x + i / kCoarse)] = 255;
    auto texture = std::make_shared<gl::Texture>(gl::TextureDesc{GL_TEXTURE_3D, GL_R8, blocks, GL_NEAREST, GL_CLAMP_TO_EDGE});
    texture->upload({GL_RED, GL_UNSIGNED_BYTE, any.data()});
    return texture;
}

std::size_t brickIndex(glm::ivec3 n, glm::ivec3 bricks) { return static_cast<std::size_t>((n.z * bricks.y + n.y) * bricks.x + n.x); }

// Each brick's value becomes the largest within `radius` bricks along each axis (a box).
void maxFilter(std::vector<float>& values, glm::ivec3 bricks, int radius)
{
    for (int axis = 0; axis < 3 && radius > 0; ++axis) {
        const std::vector<float> before = values;
        for (int k = 0; k < bricks.z; ++k)
            for (int j = 0; j < bricks.y; ++j)
                for (int i = 0; i < bricks.x; ++i) {
                    glm::ivec3 n{i, j, k};
                    const int at = n[axis];
                    float most = 0.0f;
                    for (n[axis] = std::max(0, at - radius); n[axis] <= std::min(bricks[axis] - 1, at + radius); ++n[axis])
                        most = std::max(most, before[brickIndex(n, bricks)]);
                    values[brickIndex({i, j, k}, bricks)] = most;
                }
    }
}

// Per brick of the volume's grid, the largest |H| a sample in it may read: each field voxel
// counts in every brick its trilinear support (one field voxel around it) touches.
std::vector<float> fieldMagnitudes(const Field& field, const Geometry& volume, glm::ivec3 bricks)
{
    std::vector<float> most(static_cast<std::size_t>(bricks.x * bricks.y * bricks.z), 0.0f);
    const Geometry& g = field.geometry;
    const double support = glm::length(g.spacing);  // mm: a field voxel's reach, corner to corner
    const double voxel = std::min({volume.spacing.x, volume.spacing.y, volume.spacing.z});
    const int pad = static_cast<int>(std::ceil(support / voxel));
    for (int k = 0; k < g.size.z; ++k)
        for (int j = 0; j < g.size.y; ++j)
            for (int i = 0; i < g.size.x; ++i) {
                const std::size_t n = field.index(i, j, k);
                const float m = static_cast<float>(glm::length(glm::dvec3(field.at(n, 0), field.at(n, 1), field.at(n, 2))));
                if (m == 0.0f) continue;
                const glm::ivec3 centre = glm::ivec3(glm::floor(volume.worldToIndex(g.indexToWorld({i, j, k})) + 0.5));
                const glm::ivec3 lo = glm::clamp((centre - pad) / kBrick, glm::ivec3(0), bricks - 1);
                const glm::ivec3 hi = glm::clamp((centre + pad) / kBrick, glm::ivec3(-1), bricks - 1);
                for (int c = lo.z; c <= hi.z; ++c)
                    for (int b = lo.y; b <= hi.y; ++b)
                        for (int a = lo.x; a <= hi.x; ++a) {
                            float& at = most[brickIndex({a, b, c}, bricks)];
                            at = std::max(at, m);
                        }
            }
    return most;
}

// Per brick, the mm the warp chain may move its samples: X_{k+1} = X_k + t a_k H_k(X_k), so
// step k reads H_k up to the steps before it away, and the reaches add up.
std::vector<float> brickReach(const std::vector<WarpStep>& warps, const Geometry& volume, glm::ivec3 bricks, double brickMm)
{
    std::vector<float> reach(static_cast<std::size_t>(bricks.x * bricks.y * bricks.z), 0.0f);
    double before = 0;  // the most the earlier steps move anything
    for (const WarpStep& w : warps) {
        std::vector<float> m = fieldMagnitudes(*w.field, volume, bricks);
        maxFilter(m, bricks, static_cast<int>(std::ceil(before / brickMm)));
        for (std::size_t b = 0; b < reach.size(); ++b) reach[b] += static_cast<float>(w.amount) * m[b];
        before += w.amount * w.field->largest();
    }
    return reach;
}

// Keeps every brick with an occupied one within its own reach (a box of bricks), by a 3D
// prefix sum of the occupied bricks.
void growByReach(std::vector<std::uint8_t>& keep, glm::ivec3 bricks, const std::vector<float>& reach, double brickMm)
{
    const glm::ivec3 p = bricks + 1;
    std::vector<std::uint32_t> sum(static_cast<std::size_t>(p.x) * p.y * p.z, 0);
    auto s = [&](int i, int j, int k) -> std::uint32_t& { return sum[(static_cast<std::size_t>(k) * p.y + j) * p.x + i]; };
    for (int k = 0; k < bricks.z; ++k)
        for (int j = 0; j < bricks.y; ++j)
            for (int i = 0; i < bricks.x; ++i)
                s(i + 1, j + 1, k + 1) = (keep[brickIndex({i, j, k}, bricks)] ? 1u : 0u) + s(i, j + 1, k + 1) + s(i + 1, j, k + 1) +
                                         s(i + 1, j + 1, k) - s(i, j, k + 1) - s(i, j + 1, k) - s(i + 1, j, k) + s(i, j, k);
    auto occupied = [&](glm::ivec3 lo, glm::ivec3 hi) {  // any kept brick in [lo, hi]
        const glm::ivec3 a = lo, b = hi + 1;
        const std::int64_t n = std::int64_t(s(b.x, b.y, b.z)) - s(a.x, b.y, b.z) - s(b.x, a.y, b.z) - s(b.x, b.y, a.z) + s(a.x, a.y, b.z) +
                               s(a.x, b.y, a.z) + s(b.x, a.y, a.z) - s(a.x, a.y, a.z);
        return n > 0;
    };
    for (int k = 0; k < bricks.z; ++k)
        for (int j = 0; j < bricks.y; ++j)
            for (int i = 0; i < bricks.x; ++i) {
                const std::size_t b = brickIndex({i, j, k}, bricks);
                const int r = static_cast<int>(std::ceil(reach[b] / brickMm));
                if (keep[b] || r == 0) continue;
                const glm::ivec3 n{i, j, k};
                if (occupied(glm::max(n - r, glm::ivec3(0)), glm::min(n + r, bricks - 1))) keep[b] = 255;
            }
}

// Per brick, whether any sample in it may be visible. Under warps of known reach the grid is
// the unwarped volume's, each brick grown by its own reach: a sample there takes its value
// from at most that far, and far from a deformation skipping stays as tight as without one.
std::vector<std::uint8_t> buildOccupancy(const compositor::Drawn& drawn, glm::ivec3 bricks, const std::vector<WarpStep>& warps)
{
    const auto tmpl = compositor::compositorTemplate("occupancy");
    ProgramRequest r = drawn.made->request;
    r.sinks.erase("position");
    r.compositorTemplate = tmpl.get();
    const GeneratedProgram generated = generateProgram(r);
    const auto program = compileProgram(*drawn.gpu, generated, r, compositor::vertexFile("fullscreen"));
    // One draw per layer of bricks: a layer is at most (4096 / kBrick)^2 pixels for any volume.
    gl::Framebuffer target(gl::FramebufferDesc{{bricks.x, bricks.y}, GL_R32F, false});
    // Its own samplers: without the position sink, fewer fragments than the frame's program has.
    bindFragments(*program, generated, uploadData(*drawn.gpu, generated), 2, 0.0f);
    program->set("u_index_to_world", drawn.box->indexToWorld);
    program->set("u_size", glm::ivec3(drawn.box->size));
    program->set("u_bricks", bricks);
    program->set("u_brick", kBrick);
    std::vector<float> alpha;
    for (int layer = 0; layer < bricks.z; ++layer) {
        program->set("u_layer", layer);
        gl::draw(drawn.gpu->gl(), {.target = &target, .program = program.get()});
        const std::vector<float> rgba = target.readColor();
        alpha.insert(alpha.end(), rgba.begin(), rgba.end());
    }
    // A brick is kept if it or a neighbour has any opacity: trilinear samples between voxel
    // centres reach one voxel into the next brick.
    std::vector<std::uint8_t> keep(static_cast<size_t>(bricks.x * bricks.y * bricks.z), 0);
    auto at = [&](int i, int j, int k) { return alpha[4 * static_cast<size_t>((k * bricks.y + j) * bricks.x + i)]; };
    for (int k = 0; k < bricks.z; ++k)
        for (int j = 0; j < bricks.y; ++j)
            for (int i = 0; i < bricks.x; ++i) {
                if (at(i, j, k) <= 0.0f) continue;
                for (int dk = -1; dk <= 1; ++dk)
                    for (int dj = -1; dj <= 1; ++dj)
                        for (int di = -1; di <= 1; ++di) {
                            const glm::ivec3 n = glm::clamp(glm::ivec3(i + di, j + dj, k + dk), glm::ivec3(0), bricks - 1);
                            keep[brickIndex(n, bricks)] = 255;
                        }
            }
    if (warps.empty()) return keep;
    const glm::dvec3 spacing = drawn.geometry.spacing;
    const double brickMm = kBrick * std::min({spacing.x, spacing.y, spacing.z});
    growByReach(keep, bricks, brickReach(warps, drawn.geometry, bricks, brickMm), brickMm);
    return keep;
}

void RaycastRenderer::buildSkipping() const
{
    gl::ScopedNode scope(drawn.nodeId);
    const std::vector<std::uint8_t> keep = buildOccupancy(drawn, bricks, warps);
    occupancy = std::make_shared<gl::Texture>(gl::TextureDesc{GL_TEXTURE_3D, GL_R8, bricks, GL_NEAREST, GL_CLAMP_TO_EDGE});
    occupancy->upload({GL_RED, GL_UNSIGNED_BYTE, keep.data()});
    coarse = coarsen(keep, bricks);
    gl::checkErrors("empty-space skipping");
}

// The region-bounded fragments' boxes, at most kMaxRegionBoxes. A fragment whose regions are
// unknown counts as everywhere.
std::vector<Box> regionBoxes(const GeneratedProgram& generated)
{
    std::vector<Box> boxes;
    for (const auto& f : generated.bounded) {
        if (!f->regions) return {Box{glm::dvec3(-1e20), glm::dvec3(1e20)}};
        for (const Box& b : *f->regions)  // two fragments on one object give one box
            if (std::none_of(boxes.begin(), boxes.end(), [&](const Box& o) { return o.lo == b.lo && o.hi == b.hi; })) boxes.push_back(b);
    }
    return mergedBoxes(std::move(boxes), kMaxRegionBoxes);
}

Settings readSettings(const NodeContext& c)
{
    Settings s;
    s.step = static_cast<float>(c.number("step"));
    s.unit = static_cast<float>(c.number("unit"));
    s.jitter = static_cast<float>(c.number("jitter"));
    s.termination = static_cast<float>(c.number("termination"));
    s.seed = c.integer("seed");
    s.maxSteps = c.integer("max_steps");
    return s;
}

std::string glsl(NodeContext& c) { return compositor::glsl(c, "raycast", layerDefines(c)); }

void check(NodeContext& c)
{
    checkClipping(c);
    compositor::compileDry(c, "raycast", "fullscreen", layerDefines(c));
}

Outputs evaluate(NodeContext& c)
{
    auto r = std::make_shared<RaycastRenderer>();
    r->importance = importancePass(c);
    r->drawn = compositor::draw(c, "raycast", "fullscreen", layerDefines(c, &r->importance));
    r->clipping = clippingOf(c);
    if (c.has("surfaces")) {
        r->surfaces = surfacePass(c);
        r->maxPeels = c.integer("peels");
    }
    r->settings = readSettings(c);
    r->bricks = (glm::ivec3(r->drawn.box->size) + kBrick - 1) / kBrick;
    // The occupancy grid is built at the first full frame, so that an edit shows at once in the
    // viewer's draft frames; `mgr render` builds it before its first picture all the same.
    r->skipEmpty = c.text("empty_space") == "auto" && occupancySafe(r->drawn.made->request);
    r->warps = warpChain(r->drawn.made->request).value_or(std::vector<WarpStep>{});
    r->regions = regionBoxes(r->drawn.made->generated);
    return {{"frame", r}};
}

const NodeRegistration registration{NodeTypeDef{
    .name = "compositor.raycast",
    .doc = "Front-to-back ray casting with fragments' GLSL.",
    .inputs = {{"volume", {Volume::kType, Labels::kType}, Arity::One},
               {"surfaces", {SurfaceLayer::kType}, Arity::Many},
               {"important", {Mesh::kType, SurfaceLayer::kType, Flashlight::kType}, Arity::Many},
               {"clip", {Plane::kType}, Arity::Many}},  // and the template's sinks
    .outputs = {{"frame", FrameSource::kType, "renders a frame for a camera"}},
    .fileParams = {},
    .cache = CachePolicy::Memory,
    .check = check,
    .evaluate = evaluate,
    .ports = [](const NodeSpec& node, const Scene&) { return compositor::ports(node, "raycast"); },
    .schema = [](const NodeSpec& node, const Scene&) { return compositor::schema(node, "raycast"); },
    .implicitFiles = [](const NodeSpec&, const Scene&) { return compositor::shaderFiles({"raycast.glsl", "occupancy.glsl", "fullscreen.vert.glsl"}); },
    .glsl = glsl,
}};

}  // namespace
}  // namespace mgr
