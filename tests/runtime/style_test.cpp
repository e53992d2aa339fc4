#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "runtime/engine/node_type.h"

namespace fs = std::filesystem;

// STYLE.md section 6: GLSL lives in shaders/, never in C++ string literals.
TEST_CASE("style: no GLSL in C++ string literals under runtime/, nodes/ and tools/")
{
    const std::regex glslInLiteral(R"re("[^"\n]*(#version|void main|gl_Frag)[^"\n]*")re");
    int files = 0;
    for (const char* tree : {"runtime", "nodes", "tools"})
        for (const auto& entry : fs::recursive_directory_iterator(fs::path(MGR_SOURCE_DIR) / tree)) {
            const auto ext = entry.path().extension();
            if (ext != ".cpp" && ext != ".h") continue;
            std::ifstream in(entry.path());
            std::stringstream text;
            text << in.rdbuf();
            ++files;
            CHECK_MESSAGE(!std::regex_search(text.str(), glslInLiteral), entry.path().string());
        }
    CHECK(files > 10);
}

// ctest registers each doctest case by its name, and CMake splits a name at ';' into two tests
// whose filters match no case: the case would never run, and ctest would pass it.
TEST_CASE("style: no test case name holds a semicolon")
{
    const std::regex badName(R"re(TEST_CASE\("[^"\n]*;[^"\n]*"\))re");
    int files = 0;
    for (const char* tree : {"runtime", "nodes", "tools", "tests"})
        for (const auto& entry : fs::recursive_directory_iterator(fs::path(MGR_SOURCE_DIR) / tree)) {
            if (entry.path().extension() != ".cpp") continue;
            std::ifstream in(entry.path());
            const std::string text((std::istreambuf_iterator<char>(in)), {});
            if (text.find("TEST_CASE(") == std::string::npos) continue;
            ++files;
            CHECK_MESSAGE(!std::regex_search(text, badName), entry.path().string());
        }
    CHECK(files > 50);
}

// A node family is one folder: every node type's .cpp (one that registers a type) has its
// schema and its test beside it.
TEST_CASE("style: every node has its schema and test beside it")
{
    int nodes = 0;
    for (const auto& family : fs::directory_iterator(fs::path(MGR_SOURCE_DIR) / "nodes"))
        for (const auto& entry : fs::directory_iterator(family.path())) {
            const fs::path p = entry.path();
            if (p.extension() != ".cpp" || p.stem().string().ends_with("_test")) continue;
            std::ifstream in(p);
            const std::string text((std::istreambuf_iterator<char>(in)), {});
            if (text.find("NodeRegistration registration") == std::string::npos) continue;  // shared code of a family
            ++nodes;
            const fs::path dir = p.parent_path();
            CHECK_MESSAGE(fs::exists(dir / (p.stem().string() + ".schema.json")), p.string());
            CHECK_MESSAGE(fs::exists(dir / (p.stem().string() + "_test.cpp")), p.string());
        }
    CHECK(nodes >= 5);
}

// The runtime knows no node family: no registered node type's name appears in runtime/ (a
// family's special case belongs in its folder, reached through a hook or a schema hint).
TEST_CASE("style: runtime/ names no node type")
{
    const auto types = mgr::NodeRegistry::instance().names();
    REQUIRE(types.size() >= 10);
    int files = 0;
    for (const auto& entry : fs::recursive_directory_iterator(fs::path(MGR_SOURCE_DIR) / "runtime")) {
        const auto ext = entry.path().extension();
        if (ext != ".cpp" && ext != ".h") continue;
        std::ifstream in(entry.path());
        std::string text, line;
        while (std::getline(in, line)) text += line.substr(0, line.find("//")) + "\n";  // code, not comments
        ++files;
        for (const auto& type : types) {
            if (type.rfind("test.", 0) == 0) continue;  // types tests register
            CHECK_MESSAGE(text.find(type) == std::string::npos, entry.path().string() << " names " << type);
        }
    }
    CHECK(files > 20);
}

// GL state is owned by runtime/gl: nodes draw through gl::draw and set uniforms through
// gl::Program, never with raw state calls that the next draw would inherit.
TEST_CASE("style: nodes/ make no raw GL state or uniform calls")
{
    const std::regex raw(R"(\b(glEnable|glDisable|glBlendFunc|glDepthFunc|glProgramUniform\w*|glUseProgram|glDrawArrays\w*|glClear\w*)\s*\()");
    int files = 0;
    for (const auto& entry : fs::recursive_directory_iterator(fs::path(MGR_SOURCE_DIR) / "nodes")) {
        const auto ext = entry.path().extension();
        if (ext != ".cpp" && ext != ".h") continue;
        std::ifstream in(entry.path());
        const std::string text((std::istreambuf_iterator<char>(in)), {});
        ++files;
        CHECK_MESSAGE(!std::regex_search(text, raw), entry.path().string());
    }
    CHECK(files > 10);
}
