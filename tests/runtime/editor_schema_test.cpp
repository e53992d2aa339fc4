#include <doctest/doctest.h>

#include <fstream>
#include <functional>
#include <sstream>

#include "runtime/base/paths.h"
#include "runtime/engine/editor_schema.h"
#include "runtime/engine/node_type.h"
#include "runtime/engine/schema_registry.h"
#include "tests/support/harness.h"

using namespace mgr;
namespace fs = std::filesystem;

namespace {

Json sceneJson(const std::string& yaml) { return yamlToJson(readYaml(yaml, "test.yaml"), "test.yaml"); }

// Every "$ref" in the document, with where it is.
void refs(const Json& value, std::vector<std::string>& out)
{
    if (value.is_object()) {
        for (auto it = value.begin(); it != value.end(); ++it) {
            if (it.key() == "$ref" && it.value().is_string()) out.push_back(it.value().get<std::string>());
            else refs(it.value(), out);
        }
    } else if (value.is_array()) {
        for (const auto& v : value) refs(v, out);
    }
}

}  // namespace

TEST_CASE("runtime/editor_schema: one document holds every node type, and every $ref points inside it")
{
    const Json schema = editorSchema();
    for (const std::string& name : NodeRegistry::instance().names()) {
        CAPTURE(name);
        CHECK(schema["$defs"].contains(name));
    }
    std::vector<std::string> all;
    refs(schema, all);
    CHECK(all.size() > 100);
    for (const std::string& ref : all) {
        CAPTURE(ref);
        REQUIRE(ref.rfind("#/", 0) == 0);
        CHECK(schema.contains(Json::json_pointer(ref.substr(1))));
    }
}

TEST_CASE("runtime/editor_schema: it checks node parameters as mgr validate does")
{
    SchemaRegistry registry;
    const std::string& key = registry.add("editor", editorSchema(), schemaDir());
    const std::string good = "mgr: 1\nnodes:\n  ct: {type: image.volume, file: ct.nrrd, window: {center: 40, width: 400}}\n"
                             "  torch: {type: shape.flashlight, center: [0, 0, 0], radius: 5}\n"
                             "output: {size: [64, 64]}\n";
    CHECK(registry.validate(key, sceneJson(good)).empty());
    // A misspelt parameter, a flashlight without a radius, a bad output key, an unknown type.
    for (const std::string bad : {"mgr: 1\nnodes:\n  ct: {type: image.volume, fiel: ct.nrrd}\n",
                                  "mgr: 1\nnodes:\n  torch: {type: shape.flashlight, center: [0, 0, 0]}\n",
                                  "mgr: 1\nnodes:\n  torch: {type: shape.flashlight, center: [0, 0, 0], radius: 0}\n",
                                  "mgr: 1\nnodes:\n  ct: {type: image.volume, file: ct.nrrd}\noutput: {sise: [64, 64]}\n",
                                  "mgr: 1\nnodes:\n  ct: {type: image.volum, file: ct.nrrd}\n"}) {
        CAPTURE(bad);
        CHECK_FALSE(registry.validate(key, sceneJson(bad)).empty());
    }
    // Every shipped scene passes it.
    for (const auto& entry : fs::directory_iterator(fs::path(MGR_SOURCE_DIR) / "scenes")) {
        if (entry.path().extension() != ".yaml") continue;  // scenes/meshes, scenes/photos
        CAPTURE(entry.path().string());
        std::ifstream in(entry.path());
        std::stringstream text;
        text << in.rdbuf();
        const auto problems = registry.validate(key, sceneJson(text.str()));
        CHECK_MESSAGE(problems.empty(), (problems.empty() ? "" : problems.front().message));
    }
}

TEST_CASE("runtime/editor_schema: schemas/editor.schema.json is current, and every scene names it for its editor")
{
    const fs::path file = fs::path(MGR_SOURCE_DIR) / "schemas" / "editor.schema.json";
    REQUIRE_MESSAGE(fs::exists(file), "run: mgr schema -o schemas/editor.schema.json");
    std::ifstream in(file);
    // mgr's own (this test binary also registers test-only node types).
    const test::CommandResult printed = test::runMgr("schema");
    REQUIRE(printed.code == 0);
    CHECK_MESSAGE(Json::parse(in) == Json::parse(printed.out), "stale: run mgr schema -o schemas/editor.schema.json");
    for (const auto& entry : fs::directory_iterator(fs::path(MGR_SOURCE_DIR) / "scenes")) {
        if (entry.path().extension() != ".yaml") continue;
        std::ifstream scene(entry.path());
        std::string first;
        std::getline(scene, first);
        CAPTURE(entry.path().string());
        CHECK(first == "# yaml-language-server: $schema=../schemas/editor.schema.json");
    }
}
