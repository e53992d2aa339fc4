// Meshes through OpenMesh (OBJ, PLY, STL), tinygltf (.gltf, .glb), MGR's OFF and VTK legacy
// readers and expat (.vtp), with MGR's checks around them: the same bytes under each extension.
#include "runtime/io/mesh_io.h"
#include "tests/fuzz/fuzz_support.h"

using namespace mgr;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    fuzz::limitMemory();
    const std::string_view bytes(reinterpret_cast<const char*>(data), size);
    for (const char* ext : {".obj", ".ply", ".off", ".stl", ".gltf", ".glb", ".vtk", ".vtp"}) {
        const auto file = fuzz::writeScratch(std::string("mesh") + ext, bytes);
        fuzz::expectClean([&] { readMesh(file); });
    }
    return 0;
}
