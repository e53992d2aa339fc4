#include "runtime/io/mesh_io.h"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "runtime/base/limits.h"
#include "runtime/engine/scene_error.h"
#include "runtime/base/text.h"
#include "runtime/io/mesh_formats.h"

namespace mgr {

namespace fs = std::filesystem;

namespace mesh_io {


// Per-vertex normals from the file where they are usable, face averages where a vertex has
// none (zero length: OpenMesh's duplicated non-manifold vertices, zero spokes).
void fillMissingNormals(Mesh& m)
{
    if (m.normals.size() != m.positions.size()) return m.computeNormals();
    std::vector<std::size_t> missing;
    for (std::size_t i = 0; i < m.normals.size(); ++i) {
        const float l = glm::length(m.normals[i]);
        if (!(l > 1e-12f) || !std::isfinite(l)) missing.push_back(i);
        else m.normals[i] /= l;
    }
    if (missing.empty()) return;
    Mesh faces;
    faces.positions = m.positions;
    faces.triangles = m.triangles;
    faces.computeNormals();
    for (std::size_t i : missing) m.normals[i] = faces.normals[i];
}

// RAS to LPS: x and y change sign; a rotation, so the winding stays.
void rasToLps(Mesh& m)
{
    for (auto* values : {&m.positions, &m.normals})
        for (auto& v : *values) v = {-v.x, -v.y, v.z};
}

// Polygon (0-based vertex indices) into a fan of triangles; degenerate fan triangles (a
// repeated index, as some writers pad triangles into quads) are left out.
void addFan(const std::vector<std::uint32_t>& polygon, std::vector<glm::uvec3>& triangles)
{
    for (std::size_t k = 1; k + 1 < polygon.size(); ++k) {
        const glm::uvec3 t{polygon[0], polygon[k], polygon[k + 1]};
        if (t.x != t.y && t.y != t.z && t.x != t.z) triangles.push_back(t);
    }
}

}  // namespace mesh_io

// Each format family lives in its own file (mesh_formats.h); this one dispatches by extension.
using mesh_io::readByu;
using mesh_io::readGltf;
using mesh_io::readOff;
using mesh_io::readVtkLegacy;
using mesh_io::readVtp;
using mesh_io::readWithOpenMesh;
using mesh_io::writeGltf;
using mesh_io::writeWithOpenMesh;

namespace {

// An inconsistent Mesh is MGR's bug, not the input's: RuntimeError.
void checkConsistent(const Mesh& m, const fs::path& path)
{
    const std::size_t n = m.positions.size();
    const auto fits = [n](std::size_t size) { return size == 0 || size == n; };
    if (!fits(m.normals.size()) || !fits(m.uvt.size()) || !fits(m.medial.size()))
        throw RuntimeError(quoted(path) + ": cannot write a mesh whose attributes and positions differ in count");
    for (const auto& t : m.triangles)
        if (t.x >= n || t.y >= n || t.z >= n)
            throw RuntimeError(quoted(path) + ": cannot write a mesh with a vertex index out of range");
}

}  // namespace

// ---------------------------------------------------------------------------------------------

const std::vector<std::string>& meshReadExtensions()
{
    static const std::vector<std::string> kExtensions{".obj", ".ply", ".stl", ".off", ".gltf", ".glb", ".byu", ".vtk", ".vtp"};
    return kExtensions;
}

const std::vector<std::string>& meshWriteExtensions()
{
    static const std::vector<std::string> kExtensions{".ply", ".stl", ".obj", ".gltf", ".glb"};
    return kExtensions;
}

std::string meshExtension(const fs::path& path)
{
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext;
}

Mesh readMesh(const fs::path& path)
{
    const std::string ext = meshExtension(path);
    const auto& known = meshReadExtensions();
    if (std::find(known.begin(), known.end(), ext) == known.end())
        throw IoError(quoted(path) + ": unsupported mesh format '" + ext + "' (supported: " + join(known, ", ") + ")");
    checkRegularFile(path, memoryBudget());
    Mesh m = ext == ".byu"                     ? readByu(path)
             : ext == ".off"                   ? readOff(path)
             : ext == ".vtk"                   ? readVtkLegacy(path)
             : ext == ".vtp"                   ? readVtp(path)
             : ext == ".gltf" || ext == ".glb" ? readGltf(path, ext)
                                               : readWithOpenMesh(path, ext);
    // Whatever the reader let through, consumers get finite positions and valid indices.
    for (std::size_t i = 0; i < m.positions.size(); ++i)
        if (!std::isfinite(m.positions[i].x) || !std::isfinite(m.positions[i].y) || !std::isfinite(m.positions[i].z))
            throw IoError(quoted(path) + ": vertex " + std::to_string(i + 1) + " has a coordinate that is not a finite number");
    for (const auto& t : m.triangles)
        if (std::max({t.x, t.y, t.z}) >= m.positions.size())
            throw IoError(quoted(path) + ": a triangle refers to a vertex that does not exist");
    return m;
}

void writeMesh(const Mesh& mesh, const fs::path& path, MeshEncoding encoding)
{
    const std::string ext = meshExtension(path);
    const auto& known = meshWriteExtensions();
    if (std::find(known.begin(), known.end(), ext) == known.end())
        throw IoError(quoted(path) + ": cannot write meshes as '" + ext + "' (supported: " + join(known, ", ") + ")");
    checkConsistent(mesh, path);
    const Mesh* out = &mesh;
    Mesh withNormals;
    if (mesh.normals.size() != mesh.positions.size()) {
        withNormals = mesh;
        withNormals.computeNormals();
        out = &withNormals;
    }
    if (ext == ".gltf" || ext == ".glb") writeGltf(*out, path, ext);
    else writeWithOpenMesh(*out, path, ext == ".obj" ? MeshEncoding::Ascii : encoding);  // OBJ is text only
}

}  // namespace mgr
