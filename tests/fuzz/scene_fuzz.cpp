// The scene loader: YAML -> JSON -> schemas -> graph, with `--set` overrides. Lines of the
// input starting "#set " are also given as overrides (`#set ct.window.width=3`).
#include "runtime/engine/graph.h"
#include "runtime/engine/scene.h"
#include "runtime/engine/schema_registry.h"
#include "tests/fuzz/fuzz_support.h"

using namespace mgr;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const std::string text(reinterpret_cast<const char*>(data), size);
    LoadOptions options;
    for (size_t at = text.find("#set "); at != std::string::npos; at = text.find("#set ", at + 1)) {
        const size_t end = text.find('\n', at);
        options.overrides.push_back(text.substr(at + 5, end == std::string::npos ? end : end - at - 5));
    }
    static SchemaRegistry schemas;  // schemas load once, as in a viewer session
    fuzz::expectClean([&] {
        const Scene scene = parseScene(text, "fuzz.yaml", fuzz::scratch(), options, schemas);
        Graph::build(scene);
    });
    return 0;
}
