#pragma once
// Reading and writing triangle meshes: OBJ, PLY, STL and OFF through OpenMesh, glTF 2.0
// (.gltf, .glb) through tinygltf, VTK polydata (.vtk legacy, .vtp XML through expat; read only), and BYU tile geometry as the seed's mgrView read it, with its
// sidecar files (seed L7278-7409). docs/meshes.md has the formats and what was verified.
#include <filesystem>
#include <string>
#include <vector>

#include "runtime/model/mesh.h"

namespace mgr {

// Extensions readMesh accepts and writeMesh writes, lower case with the dot: ".obj", ".glb", ...
const std::vector<std::string>& meshReadExtensions();
const std::vector<std::string>& meshWriteExtensions();
// The path's extension, lower case ("cube.BYU" -> ".byu").
std::string meshExtension(const std::filesystem::path& path);

// A mesh in world millimetres (LPS), by extension. Polygons are fanned into triangles; normals
// come from the file, else (BYU) the spokes to the medial sidecar, else face averages. Throws
// IoError naming the file, and for BYU the line: "'cube.byu':7: expected a number, got 'x'".
Mesh readMesh(const std::filesystem::path& path);

// PLY only: glTF is binary (.glb) or JSON with embedded buffers (.gltf) by its extension.
enum class MeshEncoding { Binary, Ascii };

// Writes by extension: .ply, .stl (binary or ASCII), .obj (ASCII) (positions, normals) or .gltf/.glb (positions, normals, and the
// (u, v, t) and medial positions as the application attributes _UVT and _MEDIAL). Through a
// temporary file and a rename: a failed write leaves no file. Normals are computed first when
// the mesh has none.
void writeMesh(const Mesh& mesh, const std::filesystem::path& path, MeshEncoding encoding = MeshEncoding::Binary);

// The seed's BYU files store each polygon in whatever winding its writer used (the cube of
// Example 1 has three faces each way). This makes the winding agree across every edge shared
// by two triangles and, for each closed connected piece, counter-clockwise seen from outside
// (positive signed volume). Returns the number of triangles flipped. Normals are not touched.
std::size_t orientTriangles(Mesh& mesh);

// Whether every edge is shared by exactly two triangles (a closed, edge-manifold surface).
bool isClosed(const Mesh& mesh);

// Closes each hole of a consistently wound mesh: every loop of edges used by one triangle only
// is fanned from a new vertex at the loop's centroid (normal: the fan's, turned away from the
// mesh's box centre; (u, v, t) and medial position: the loop's means). Returns the holes closed.
// A boundary that does not form loops (a non-manifold edge) is left open: check isClosed.
std::size_t closeHoles(Mesh& mesh);

}  // namespace mgr
