#pragma once
// JSON Schemas for the scene file and for each node type, validated through valijson's
// nlohmann adapter. The schemas are also where parameter defaults live: nodes read them from
// here, so a default is written once.
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "runtime/engine/yaml_json.h"

namespace valijson {
class Schema;
}

namespace mgr {

struct SchemaProblem {
    std::vector<std::string> path;  // keys and indices from the validated value's root
    std::string message;
};

class SchemaRegistry {
public:
    SchemaRegistry();
    ~SchemaRegistry();
    SchemaRegistry(const SchemaRegistry&) = delete;
    SchemaRegistry& operator=(const SchemaRegistry&) = delete;

    // Loads (once) and returns the key under which `file` is registered. Throws RuntimeError if
    // the schema itself is broken: that is MGR's bug, not the user's.
    const std::string& load(const std::filesystem::path& file);
    // Registers a schema made in memory (a fragment's, from its header) under `key`, replacing
    // any earlier one; its relative $refs resolve against `base`.
    const std::string& add(const std::string& key, Json schema, const std::filesystem::path& base);

    // Problems of `value` against the schema, most specific first; empty when valid. Unknown
    // keys are reported with a "did you mean" suggestion before any other problem.
    std::vector<SchemaProblem> validate(const std::string& key, const Json& value) const;

    // The "default" the schema gives for the value at `path`, or nullptr.
    const Json* defaultAt(const std::string& key, const std::vector<std::string>& path) const;

    // The subschema describing the value at `path` (after $ref), or nullptr.
    const Json* subschemaAt(const std::string& key, const std::vector<std::string>& path) const;

private:
    struct Entry;
    struct Cursor;
    Cursor resolve(Cursor cursor) const;
    // The (unresolved) subschema at `path`, or an empty cursor.
    Cursor walk(const std::string& key, const std::vector<std::string>& path) const;
    std::vector<Cursor> children(const Cursor& cursor, const std::string& segment) const;
    const Json& document(const std::filesystem::path& file) const;
    void checkKeys(const Json& value, const Cursor& schema, std::vector<std::string>& path,
                   std::vector<SchemaProblem>& out) const;
    static void checkWords(const Json& value, std::vector<std::string>& path, std::vector<SchemaProblem>& out);
    std::string explain(const std::string& key, const std::vector<std::string>& path, const std::string& description,
                        const Json& root) const;

    std::map<std::string, std::unique_ptr<Entry>> entries_;
    mutable std::map<std::filesystem::path, Json> documents_;
};

}  // namespace mgr
