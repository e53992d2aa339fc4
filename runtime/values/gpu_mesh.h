#pragma once
// A mesh's copy on the GPU: one vertex buffer per attribute and an index buffer, in a vertex
// array whose attribute locations every surface vertex shader shares (shaders/compositors/
// surface.vert.glsl). Attributes the mesh lacks are constant: (u, v, t) and the medial position
// read 0 there, and `hasUvt` / `hasMedial` say so.
#include <memory>
#include <optional>
#include <string>

#include "runtime/gl/objects.h"
#include "runtime/model/mesh.h"

namespace mgr {

enum MeshAttribute : GLuint { kPositionAttribute = 0, kNormalAttribute = 1, kUvtAttribute = 2, kMedialAttribute = 3 };

struct GpuMesh {
    gl::VertexArray vertices;
    gl::Buffer positions, normals, uvt, medial, indices;
    int indexCount = 0;
    bool hasUvt = false, hasMedial = false;
};

// Needs a current GL context. The mesh must pass meshProblem.
std::shared_ptr<const GpuMesh> uploadMesh(const Mesh& mesh);

// Why a mesh cannot be drawn (no faces, a vertex that is not finite, an index past the last
// vertex, attribute arrays of another length), or nullopt.
std::optional<std::string> meshProblem(const Mesh& mesh);

}  // namespace mgr
