// Pablo's .m3d medial model files.
#include "nodes/shape/m3d.h"
#include "tests/fuzz/fuzz_support.h"

using namespace mgr;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    fuzz::limitMemory();
    const auto file = fuzz::writeScratch("model.m3d", {reinterpret_cast<const char*>(data), size});
    fuzz::expectClean([&] { readM3d(file); });
    return 0;
}
