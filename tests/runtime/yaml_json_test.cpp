#include <doctest/doctest.h>

#include "runtime/engine/yaml_json.h"

using namespace mgr;

TEST_CASE("runtime/yaml_json: plain scalars are typed by the YAML 1.2 core schema")
{
    const Json j = yamlToJson(YAML::Load("{a: 1, b: -2.5, c: true, d: ~, e: hello, f: 1e3, g: '12', h: \"true\"}"), "t");
    CHECK(j["a"].is_number_integer());
    CHECK(j["a"] == 1);
    CHECK(j["b"] == doctest::Approx(-2.5));
    CHECK(j["c"] == true);
    CHECK(j["d"].is_null());
    CHECK(j["e"] == "hello");
    CHECK(j["f"] == doctest::Approx(1000.0));
    CHECK(j["g"] == "12");    // quoted: a string
    CHECK(j["h"] == "true");  // quoted: a string
}

TEST_CASE("runtime/yaml_json: a repeated key is an error at its second line")
{
    try {
        yamlToJson(YAML::Load("a: 1\nb: 2\na: 3\n"), "scene.yaml");
        FAIL("no error");
    } catch (const SceneError& e) {
        CHECK(e.line() == 3);
        CHECK(e.path() == "scene.yaml");
        CHECK(e.message().find("first at line 1") != std::string::npos);
    }
}

TEST_CASE("runtime/yaml_json: marks are 1-based and reach into sequences")
{
    const YAML::Node root = YAML::Load("nodes:\n  ct:\n    size: [1, 2,\n      3]\n");
    const SourceMark m = markAt(root, {"nodes", "ct", "size", "2"}, "s.yaml");
    CHECK(m.line == 4);
    CHECK(m.column == 7);
    // A missing key falls back to the deepest node that exists.
    CHECK(markAt(root, {"nodes", "ct", "nope"}, "s.yaml").line == 3);
}
