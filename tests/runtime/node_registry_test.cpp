#include <doctest/doctest.h>

#include "runtime/engine/node_type.h"
#include "runtime/engine/schema_registry.h"
#include "runtime/base/text.h"

using namespace mgr;

TEST_CASE("runtime/node_registry: every registered type has a schema that names it")
{
    SchemaRegistry schemas;
    const auto names = NodeRegistry::instance().names();
    CHECK(names.size() >= 5);
    for (const auto& name : names) {
        if (name.rfind("test.", 0) == 0) continue;  // types tests register, with schemas in memory
        CAPTURE(name);
        const NodeTypeDef* def = NodeRegistry::instance().find(name);
        REQUIRE(def);
        CHECK((!def->outputs.empty() || def->ports));  // fragments take their ports from their header
        CHECK(def->evaluate);
        const std::string& key = schemas.load(def->schemaFile());
        const Json* type = schemas.subschemaAt(key, {"type"});
        REQUIRE(type);
        CHECK(type->value("const", "") == name);
        // Every input parameter and file parameter is a property the schema knows.
        for (const auto& in : def->inputs) CHECK_MESSAGE(schemas.subschemaAt(key, split(in.key, '.')), in.key);
        for (const auto& file : def->fileParams) CHECK_MESSAGE(schemas.subschemaAt(key, split(file, '.')), file);
    }
}
