// glTF 2.0 (.gltf, .glb) through tinygltf: reading a scene's triangles, writing one mesh.
#include "runtime/io/mesh_formats.h"

#include <tiny_gltf.h>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <numeric>

#include "runtime/engine/scene_error.h"
#include "runtime/base/paths.h"
#include "runtime/base/text.h"

namespace mgr::mesh_io {

namespace fs = std::filesystem;

namespace {

// Images are not needed for geometry: accept them without decoding.
bool skipImage(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int, void*)
{
    return true;
}

class GltfReader {
public:
    GltfReader(const tinygltf::Model& model, const fs::path& path) : model_(model), path_(path) {}

    Mesh read();

private:
    struct View {
        const unsigned char* data = nullptr;
        std::size_t count = 0;
        std::size_t stride = 0;
    };
    View view(int accessor, int type, const std::vector<int>& componentTypes, const std::string& what) const;
    std::vector<glm::vec3> vec3s(int accessor, const std::string& what) const;
    std::vector<std::uint32_t> indices(int accessor) const;
    void addNode(int node, const glm::dmat4& parent, int depth);
    void addMesh(int mesh, const glm::dmat4& transform);
    void addPrimitive(const tinygltf::Primitive& p, const glm::dmat4& transform);
    bool attribute(const tinygltf::Primitive& p, const std::string& name, std::vector<glm::vec3>& out, std::size_t n) const;
    IoError error(const std::string& message) const { return IoError(quoted(path_) + ": " + message); }

    const tinygltf::Model& model_;
    fs::path path_;
    Mesh mesh_;
    bool allNormals_ = true, allUvt_ = true, allMedial_ = true;
};

// A bounds-checked window on an accessor's bytes.
GltfReader::View GltfReader::view(int index, int type, const std::vector<int>& componentTypes, const std::string& what) const
{
    if (index < 0 || static_cast<std::size_t>(index) >= model_.accessors.size())
        throw error(what + ": accessor " + std::to_string(index) + " does not exist");
    const tinygltf::Accessor& a = model_.accessors[static_cast<std::size_t>(index)];
    if (a.type != type || std::find(componentTypes.begin(), componentTypes.end(), a.componentType) == componentTypes.end())
        throw error(what + ": unsupported accessor layout (type " + std::to_string(a.type) + ", component type " +
                    std::to_string(a.componentType) + ")");
    if (a.sparse.isSparse) throw error(what + ": sparse accessors are not supported");
    if (a.bufferView < 0 || static_cast<std::size_t>(a.bufferView) >= model_.bufferViews.size())
        throw error(what + ": accessor " + std::to_string(index) + " has no buffer view");
    const tinygltf::BufferView& v = model_.bufferViews[static_cast<std::size_t>(a.bufferView)];
    if (v.buffer < 0 || static_cast<std::size_t>(v.buffer) >= model_.buffers.size())
        throw error(what + ": buffer view " + std::to_string(a.bufferView) + " names a missing buffer");
    const std::vector<unsigned char>& bytes = model_.buffers[static_cast<std::size_t>(v.buffer)].data;
    const std::size_t element = static_cast<std::size_t>(tinygltf::GetComponentSizeInBytes(a.componentType)) *
                                static_cast<std::size_t>(tinygltf::GetNumComponentsInType(a.type));
    View out;
    out.count = a.count;
    out.stride = v.byteStride ? v.byteStride : element;
    // Every number here comes from the file: compare without overflowing.
    bool fits = v.byteOffset <= bytes.size() && v.byteLength <= bytes.size() - v.byteOffset && out.stride >= element &&
                a.byteOffset <= v.byteLength;
    const std::size_t available = fits ? v.byteLength - a.byteOffset : 0;
    if (fits && a.count > 0) fits = available >= element && (available - element) / out.stride >= a.count - 1;
    if (!fits) throw error(what + ": accessor " + std::to_string(index) + " reaches past the end of its buffer");
    const std::size_t start = v.byteOffset + a.byteOffset;
    out.data = bytes.data() + start;
    return out;
}

std::vector<glm::vec3> GltfReader::vec3s(int accessor, const std::string& what) const
{
    const View v = view(accessor, TINYGLTF_TYPE_VEC3, {TINYGLTF_COMPONENT_TYPE_FLOAT}, what);
    std::vector<glm::vec3> out(v.count);
    for (std::size_t i = 0; i < v.count; ++i) std::memcpy(&out[i], v.data + i * v.stride, sizeof(glm::vec3));
    return out;
}

std::vector<std::uint32_t> GltfReader::indices(int accessor) const
{
    const View v = view(accessor, TINYGLTF_TYPE_SCALAR,
                        {TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT,
                         TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT},
                        "indices");
    const int type = model_.accessors[static_cast<std::size_t>(accessor)].componentType;
    std::vector<std::uint32_t> out(v.count);
    for (std::size_t i = 0; i < v.count; ++i) {
        const unsigned char* at = v.data + i * v.stride;
        if (type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE) out[i] = *at;
        else if (type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT) {
            std::uint16_t s;
            std::memcpy(&s, at, 2);
            out[i] = s;
        } else std::memcpy(&out[i], at, 4);
    }
    return out;
}

// An optional per-vertex vec3 attribute; false (and zeros, to keep counts aligned) when absent.
bool GltfReader::attribute(const tinygltf::Primitive& p, const std::string& name, std::vector<glm::vec3>& out,
                           std::size_t n) const
{
    const auto it = p.attributes.find(name);
    std::vector<glm::vec3> values = it == p.attributes.end() ? std::vector<glm::vec3>(n) : vec3s(it->second, name);
    if (values.size() != n) throw error(name + " has " + std::to_string(values.size()) + " values for " + std::to_string(n) + " positions");
    out.insert(out.end(), values.begin(), values.end());
    return it != p.attributes.end();
}

// Triangles, strips and fans; points and lines carry no surface and are skipped.
std::vector<glm::uvec3> primitiveTriangles(int mode, const std::vector<std::uint32_t>& v)
{
    std::vector<glm::uvec3> out;
    const auto add = [&out](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
        if (a != b && b != c && a != c) out.push_back({a, b, c});
    };
    if (mode == TINYGLTF_MODE_TRIANGLES)
        for (std::size_t i = 0; i + 2 < v.size(); i += 3) add(v[i], v[i + 1], v[i + 2]);
    if (mode == TINYGLTF_MODE_TRIANGLE_STRIP)  // odd triangles swap their first two to keep the winding
        for (std::size_t i = 0; i + 2 < v.size(); ++i) add(v[i + (i % 2)], v[i + 1 - (i % 2)], v[i + 2]);
    if (mode == TINYGLTF_MODE_TRIANGLE_FAN)
        for (std::size_t i = 1; i + 1 < v.size(); ++i) add(v[0], v[i], v[i + 1]);
    return out;
}

void GltfReader::addPrimitive(const tinygltf::Primitive& p, const glm::dmat4& transform)
{
    if (p.mode != TINYGLTF_MODE_TRIANGLES && p.mode != TINYGLTF_MODE_TRIANGLE_STRIP && p.mode != TINYGLTF_MODE_TRIANGLE_FAN)
        return;
    const auto position = p.attributes.find("POSITION");
    if (position == p.attributes.end()) throw error("a triangle primitive without POSITION");
    const std::vector<glm::vec3> positions = vec3s(position->second, "POSITION");
    const std::size_t n = positions.size(), base = mesh_.positions.size();
    std::vector<std::uint32_t> order(n);
    if (p.indices >= 0) order = indices(p.indices);
    else std::iota(order.begin(), order.end(), 0u);
    for (std::uint32_t i : order)
        if (i >= n) throw error("index " + std::to_string(i) + " is outside the primitive's " + std::to_string(n) + " vertices");

    const glm::dmat3 linear(transform);
    const glm::dmat3 normalMatrix = glm::transpose(glm::inverse(linear));
    const bool mirrored = glm::determinant(linear) < 0;  // a mirror turns the winding inside out
    const auto point = [&transform](const glm::vec3& p) { return glm::vec3(transform * glm::dvec4(p, 1.0)); };
    for (const auto& q : positions) mesh_.positions.push_back(point(q));
    allNormals_ = attribute(p, "NORMAL", mesh_.normals, n) && allNormals_;
    allUvt_ = attribute(p, "_UVT", mesh_.uvt, n) && allUvt_;
    allMedial_ = attribute(p, "_MEDIAL", mesh_.medial, n) && allMedial_;
    for (std::size_t i = base; i < mesh_.positions.size(); ++i) {
        mesh_.normals[i] = glm::vec3(normalMatrix * glm::dvec3(mesh_.normals[i]));
        mesh_.medial[i] = point(mesh_.medial[i]);
    }
    for (glm::uvec3 t : primitiveTriangles(p.mode, order)) {
        if (mirrored) std::swap(t.y, t.z);
        mesh_.triangles.push_back(t + glm::uvec3(static_cast<std::uint32_t>(base)));
    }
}

void GltfReader::addMesh(int index, const glm::dmat4& transform)
{
    if (index < 0 || static_cast<std::size_t>(index) >= model_.meshes.size())
        throw error("a node refers to mesh " + std::to_string(index) + ", which does not exist");
    for (const auto& p : model_.meshes[static_cast<std::size_t>(index)].primitives) addPrimitive(p, transform);
}

// glTF's world is in metres with +Y up and the front facing +Z (glTF 2.0, 3.4); MGR's is LPS
// millimetres. Up is superior, the front anterior, so glTF's +X is the patient's left:
// glTF (X, Y, Z) = (L, S, A) / 1000 = (x, z, -y) / 1000.
glm::dmat4 gltfFromLps()
{
    glm::dmat4 m(0.0);
    m[0] = {0.001, 0, 0, 0};   // LPS x (left) -> glTF +X
    m[1] = {0, 0, -0.001, 0};  // LPS y (posterior) -> glTF -Z
    m[2] = {0, 0.001, 0, 0};   // LPS z (superior) -> glTF +Y
    m[3] = {0, 0, 0, 1};
    return m;
}

// The node's local transform: its matrix, else translation * rotation * scale.
glm::dmat4 localTransform(const tinygltf::Node& n)
{
    if (n.matrix.size() == 16) {
        glm::dmat4 m;
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r) m[c][r] = n.matrix[static_cast<std::size_t>(c * 4 + r)];  // column-major, as glm
        return m;
    }
    glm::dmat4 m(1.0);
    if (n.translation.size() == 3) m = glm::translate(m, glm::dvec3(n.translation[0], n.translation[1], n.translation[2]));
    if (n.rotation.size() == 4)  // glTF stores (x, y, z, w); glm's constructor takes w first
        m = m * glm::mat4_cast(glm::dquat(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2]));
    if (n.scale.size() == 3) m = glm::scale(m, glm::dvec3(n.scale[0], n.scale[1], n.scale[2]));
    return m;
}

void GltfReader::addNode(int index, const glm::dmat4& parent, int depth)
{
    // glTF's node hierarchy is a forest; a deeper chain means a cycle in a corrupt file.
    if (depth > 256) throw error("the node hierarchy is deeper than 256 (a cycle?)");
    if (index < 0 || static_cast<std::size_t>(index) >= model_.nodes.size())
        throw error("a scene refers to node " + std::to_string(index) + ", which does not exist");
    const tinygltf::Node& n = model_.nodes[static_cast<std::size_t>(index)];
    const glm::dmat4 transform = parent * localTransform(n);
    if (n.mesh >= 0) addMesh(n.mesh, transform);
    for (int child : n.children) addNode(child, transform, depth + 1);
}

Mesh GltfReader::read()
{
    // The default scene's nodes with their transforms; a file without scenes: every mesh as is.
    // Nodes form trees: one parent at most. A node shared by two parents, again and again,
    // would make the walk below exponential in the depth.
    std::vector<int> parents(model_.nodes.size(), 0);
    for (const auto& n : model_.nodes)
        for (int child : n.children) {
            if (child < 0 || static_cast<std::size_t>(child) >= model_.nodes.size())
                throw error("a node has child " + std::to_string(child) + ", which does not exist");
            if (++parents[static_cast<std::size_t>(child)] > 1)
                throw error("node " + std::to_string(child) + " has two parents (glTF nodes form trees)");
        }
    if (!model_.scenes.empty()) {
        const std::size_t scene = model_.defaultScene >= 0 ? static_cast<std::size_t>(model_.defaultScene) : 0;
        if (scene >= model_.scenes.size()) throw error("the default scene does not exist");
        for (int node : model_.scenes[scene].nodes) addNode(node, glm::inverse(gltfFromLps()), 0);
    } else {
        for (std::size_t i = 0; i < model_.meshes.size(); ++i) addMesh(static_cast<int>(i), glm::inverse(gltfFromLps()));
    }
    if (mesh_.triangles.empty()) throw error("no triangle primitives");
    if (!allNormals_) mesh_.normals.clear();
    if (!allUvt_) mesh_.uvt.clear();
    if (!allMedial_) mesh_.medial.clear();
    fillMissingNormals(mesh_);
    return std::move(mesh_);
}

}  // namespace

Mesh readGltf(const fs::path& path, const std::string& ext)
{
    tinygltf::TinyGLTF loader;
    loader.SetImageLoader(skipImage, nullptr);
    tinygltf::Model model;
    std::string err, warn;
    bool ok = false;
    try {
        ok = ext == ".glb" ? loader.LoadBinaryFromFile(&model, &err, &warn, path.string())
                           : loader.LoadASCIIFromFile(&model, &err, &warn, path.string());
    } catch (const std::exception& e) {
        err = e.what();
    }
    if (!ok) {
        const auto lines = split(err, '\n');
        throw IoError(quoted(path) + ": not a readable glTF file" + (lines.empty() || lines[0].empty() ? "" : " (" + lines[0] + ")"));
    }
    return GltfReader(model, path).read();
}

namespace {

// Appends `count` elements (tightly packed, `bytes` in all) as a buffer view and an accessor;
// returns the accessor's index.
int appendAccessor(tinygltf::Model& model, const void* data, std::size_t bytes, std::size_t count, int type,
                   int componentType, int target)
{
    auto& buffer = model.buffers[0].data;
    while (buffer.size() % 4) buffer.push_back(0);  // glTF wants every accessor 4-byte aligned
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = buffer.size();
    view.byteLength = bytes;
    view.target = target;
    const auto* raw = static_cast<const unsigned char*>(data);
    buffer.insert(buffer.end(), raw, raw + bytes);
    model.bufferViews.push_back(view);
    tinygltf::Accessor accessor;
    accessor.bufferView = static_cast<int>(model.bufferViews.size() - 1);
    accessor.type = type;
    accessor.componentType = componentType;
    accessor.count = count;
    model.accessors.push_back(accessor);
    return static_cast<int>(model.accessors.size() - 1);
}

tinygltf::Model gltfModel(const Mesh& mesh)
{
    tinygltf::Model model;
    model.asset.version = "2.0";
    model.asset.generator = "MGR " MGR_VERSION;
    model.buffers.resize(1);
    tinygltf::Primitive primitive;
    primitive.mode = TINYGLTF_MODE_TRIANGLES;
    const auto vec3 = [&](const std::vector<glm::vec3>& values) {
        return appendAccessor(model, values.data(), values.size() * sizeof(glm::vec3), values.size(), TINYGLTF_TYPE_VEC3,
                              TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TARGET_ARRAY_BUFFER);
    };
    primitive.attributes["POSITION"] = vec3(mesh.positions);
    auto& position = model.accessors.back();  // the spec requires POSITION's bounds
    const glm::vec3 lo = mesh.boundsMin(), hi = mesh.boundsMax();
    position.minValues = {lo.x, lo.y, lo.z};
    position.maxValues = {hi.x, hi.y, hi.z};
    primitive.attributes["NORMAL"] = vec3(mesh.normals);
    // Application-specific attributes start with an underscore (glTF 2.0, 3.7.2.1).
    if (!mesh.uvt.empty()) primitive.attributes["_UVT"] = vec3(mesh.uvt);
    if (!mesh.medial.empty()) primitive.attributes["_MEDIAL"] = vec3(mesh.medial);
    primitive.indices = appendAccessor(model, mesh.triangles.data(), mesh.triangles.size() * sizeof(glm::uvec3),
                                       mesh.triangles.size() * 3, TINYGLTF_TYPE_SCALAR,
                                       TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
    tinygltf::Mesh gltfMesh;
    gltfMesh.primitives.push_back(primitive);
    model.meshes.push_back(gltfMesh);
    // The vertices stay in LPS millimetres, exact; the node places them in glTF's world.
    tinygltf::Node node;
    node.mesh = 0;
    const glm::dmat4 toGltf = gltfFromLps();
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) node.matrix.push_back(toGltf[c][r]);  // column-major, as glm
    model.nodes.push_back(node);
    tinygltf::Scene scene;
    scene.nodes = {0};
    model.scenes.push_back(scene);
    model.defaultScene = 0;
    return model;
}

}  // namespace

void writeGltf(const Mesh& mesh, const fs::path& path, const std::string& ext)
{
    const tinygltf::Model model = gltfModel(mesh);
    writeThroughTemporary(path, [&](const fs::path& temp) {
        std::ofstream out(temp, std::ios::binary);
        tinygltf::TinyGLTF writer;
        const bool binary = ext == ".glb";
        // .gltf: one JSON file, its buffer embedded as a base64 data URI.
        if (!out || !writer.WriteGltfSceneToStream(&model, out, !binary, binary) || !out.flush())
            throw IoError(quoted(path) + ": cannot write");
    });
}

}  // namespace mgr::mesh_io
