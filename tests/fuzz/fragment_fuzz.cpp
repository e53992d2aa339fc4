// Fragment files: the YAML header, the signature the body must declare.
#include "runtime/glsl/fragment_def.h"
#include "tests/fuzz/fuzz_support.h"

using namespace mgr;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const std::string text(reinterpret_cast<const char*>(data), size);
    fuzz::expectClean([&] {
        const FragmentDef d = FragmentDef::parseText(text, "fuzz.glsl");
        d.expectedSignature();
    });
    return 0;
}
