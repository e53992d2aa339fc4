#pragma once
// The mesh format families' readers and writers, and the helpers they share (private to runtime/io/mesh_*.cpp).
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "runtime/base/paths.h"
#include "runtime/io/mesh_io.h"

namespace mgr::mesh_io {

// mesh_io.cpp: shared by the format families.
void fillMissingNormals(Mesh& m);  // the file's normals where usable, else face averages
void addFan(const std::vector<std::uint32_t>& polygon, std::vector<glm::uvec3>& triangles);  // 0-based, degenerates dropped
void rasToLps(Mesh& m);  // 3D Slicer's SPACE=RAS files: x and y change sign (a rotation: the winding stays)

// mesh_byu.cpp: BYU with its sidecars (name-normals.byu, name-uvt.byu, name-mpos.byu).
Mesh readByu(const std::filesystem::path& path);

// mesh_off.cpp: ASCII OFF.
Mesh readOff(const std::filesystem::path& path);

// mesh_openmesh.cpp: OBJ, PLY, STL (`ext` lower case with the dot); writes PLY.
Mesh readWithOpenMesh(const std::filesystem::path& path, const std::string& ext);
void writeWithOpenMesh(const Mesh& mesh, const std::filesystem::path& path, MeshEncoding encoding);

// mesh_vtk.cpp: VTK polydata, legacy (.vtk, read by MGR) and XML (.vtp, through expat and zlib).
Mesh readVtkLegacy(const std::filesystem::path& path);
Mesh readVtp(const std::filesystem::path& path);

// mesh_gltf.cpp: glTF 2.0, ".gltf" (JSON, embedded buffers) or ".glb" (binary) by `ext`.
Mesh readGltf(const std::filesystem::path& path, const std::string& ext);
void writeGltf(const Mesh& mesh, const std::filesystem::path& path, const std::string& ext);

}  // namespace mgr::mesh_io
