// The viewer's script format (`mgr view --script`).
#include "tests/fuzz/fuzz_support.h"
#include "tools/viewer/script.h"

using namespace mgr;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const auto file = fuzz::writeScratch("session.yaml", {reinterpret_cast<const char*>(data), size});
    fuzz::expectClean([&] { viewer::loadScript(file); });
    return 0;
}
