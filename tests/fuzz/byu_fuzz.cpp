// BYU tile geometry with its sidecars: the input is the .byu text, then optionally
// "\n--- uvt\n", "\n--- mpos\n" and "\n--- normals\n" parts for mesh-uvt.byu and the others.
#include "runtime/io/mesh_io.h"
#include "tests/fuzz/fuzz_support.h"

using namespace mgr;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    fuzz::limitMemory();
    const auto files = fuzz::parts({reinterpret_cast<const char*>(data), size});
    static const char* kSidecars[] = {"uvt", "mpos", "normals"};
    std::error_code ec;
    for (const char* kind : kSidecars) std::filesystem::remove(fuzz::scratch() / ("mesh-" + std::string(kind) + ".byu"), ec);
    std::filesystem::path mesh;
    for (const auto& [name, text] : files) {
        if (name.empty()) mesh = fuzz::writeScratch("mesh.byu", text);
        for (const char* kind : kSidecars)
            if (name == kind) fuzz::writeScratch("mesh-" + name + ".byu", text);
    }
    fuzz::expectClean([&] { readMesh(mesh); });
    return 0;
}
