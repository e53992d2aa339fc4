#include <doctest/doctest.h>

#include <fstream>

#include "runtime/glsl/fragment_cache.h"
#include "nodes/shader/fragment.h"
#include "runtime/glsl/program_builder.h"

using namespace mgr;
namespace fs = std::filesystem;

// STYLE.md section 1: every fragment's header parses, its schema is generated and current,
// and it has its test.
TEST_CASE("library: every fragment parses, has a current schema and a test")
{
    int count = 0;
    for (const auto& entry : fs::directory_iterator(shaderDir() / "fragments")) {
        if (entry.path().extension() != ".glsl") continue;
        ++count;
        const std::string stem = entry.path().stem().string();
        CAPTURE(stem);
        const auto def = cachedFragment(entry.path());  // parsing also checks the signature against the header
        CHECK(def->name == stem);
        const fs::path schemaFile = fs::path(MGR_SOURCE_DIR) / "schemas" / "fragments" / (stem + ".schema.json");
        REQUIRE_MESSAGE(fs::exists(schemaFile), "run: mgr fragment-schemas schemas/fragments");
        std::ifstream in(schemaFile);
        CHECK_MESSAGE(Json::parse(in) == fragmentSchema(*def, true), "stale: run mgr fragment-schemas schemas/fragments");
        CHECK(fs::exists(fs::path(MGR_TEST_DIR) / "fragments" / (stem + "_test.cpp")));
    }
    CHECK(count >= 7);
}
