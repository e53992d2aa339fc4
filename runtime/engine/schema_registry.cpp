#include "runtime/engine/schema_registry.h"

#include <cctype>
#include <valijson/adapters/nlohmann_json_adapter.hpp>
#include <valijson/schema.hpp>
#include <valijson/schema_parser.hpp>
#include <valijson/validation_results.hpp>
#include <valijson/validator.hpp>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "runtime/base/text.h"

namespace mgr {

namespace fs = std::filesystem;

struct SchemaRegistry::Entry {
    fs::path file;
    valijson::Schema schema;
};

// A position inside some schema document: the node and the file it came from (for $ref).
struct SchemaRegistry::Cursor {
    const Json* node = nullptr;
    fs::path file;
};

SchemaRegistry::SchemaRegistry() = default;
SchemaRegistry::~SchemaRegistry() = default;

const Json& SchemaRegistry::document(const fs::path& file) const
{
    const fs::path key = fs::weakly_canonical(file);
    auto it = documents_.find(key);
    if (it != documents_.end()) return it->second;
    std::ifstream in(key);
    if (!in) throw RuntimeError("schema not found: " + key.string() + " (is MGR_HOME right?)");
    try {
        return documents_.emplace(key, Json::parse(in)).first->second;
    } catch (const Json::exception& e) {
        throw RuntimeError("schema " + key.string() + " is not valid JSON: " + e.what());
    }
}

const std::string& SchemaRegistry::load(const fs::path& file)
{
    const std::string key = fs::weakly_canonical(file).string();
    if (auto it = entries_.find(key); it != entries_.end()) return it->first;
    const Json& doc = document(file);
    auto entry = std::make_unique<Entry>();
    entry->file = key;
    const fs::path base = fs::path(key).parent_path();
    // Cross-file $refs are relative to the referring schema's folder; documents_ owns the JSON.
    auto fetch = [this, base](const std::string& uri) -> const Json* { return &document(base / uri); };
    auto release = [](const Json*) {};
    try {
        valijson::SchemaParser parser(valijson::SchemaParser::kDraft7);
        parser.populateSchema(valijson::adapters::NlohmannJsonAdapter(doc), entry->schema, fetch, release);
    } catch (const std::exception& e) {
        throw RuntimeError("schema " + key + " cannot be parsed: " + e.what());
    }
    return entries_.emplace(key, std::move(entry)).first->first;
}

const std::string& SchemaRegistry::add(const std::string& key, Json schema, const fs::path& base)
{
    // The document lives in documents_ under a path inside `base`, so relative $refs resolve.
    const fs::path file = fs::weakly_canonical(base) / ("<" + std::to_string(std::hash<std::string>{}(key)) + ">.json");
    documents_[file] = std::move(schema);
    auto entry = std::make_unique<Entry>();
    entry->file = file;
    auto fetch = [this, base](const std::string& uri) -> const Json* { return &document(base / uri); };
    auto release = [](const Json*) {};
    try {
        valijson::SchemaParser parser(valijson::SchemaParser::kDraft7);
        parser.populateSchema(valijson::adapters::NlohmannJsonAdapter(documents_[file]), entry->schema, fetch, release);
    } catch (const std::exception& e) {
        throw RuntimeError("generated schema for " + key + " cannot be parsed: " + e.what());
    }
    entries_[key] = std::move(entry);
    return entries_.find(key)->first;
}

SchemaRegistry::Cursor SchemaRegistry::resolve(Cursor cursor) const
{
    for (int hops = 0; hops < 16 && cursor.node && cursor.node->is_object(); ++hops) {
        const auto ref = cursor.node->find("$ref");
        if (ref == cursor.node->end() || !ref->is_string()) break;
        const std::string text = ref->get<std::string>();
        const size_t hash = text.find('#');
        const std::string uri = text.substr(0, hash);
        const std::string pointer = hash == std::string::npos ? "" : text.substr(hash + 1);
        if (!uri.empty()) cursor.file = fs::weakly_canonical(cursor.file.parent_path() / uri);
        const Json& doc = document(cursor.file);
        try {
            cursor.node = &doc.at(Json::json_pointer(pointer));
        } catch (const Json::exception&) {
            return {};
        }
    }
    return cursor;
}

std::vector<SchemaRegistry::Cursor> SchemaRegistry::children(const Cursor& at, const std::string& segment) const
{
    const Cursor c = resolve(at);
    std::vector<Cursor> out;
    if (!c.node || !c.node->is_object()) return out;
    const Json& s = *c.node;
    if (auto p = s.find("properties"); p != s.end() && p->contains(segment)) out.push_back({&(*p)[segment], c.file});
    if (auto items = s.find("items"); items != s.end()) {
        if (items->is_object()) out.push_back({&*items, c.file});
        else if (items->is_array()) {
            const size_t index = static_cast<size_t>(std::strtoul(segment.c_str(), nullptr, 10));
            if (index < items->size()) out.push_back({&(*items)[index], c.file});
        }
    }
    if (out.empty())
        if (auto extra = s.find("additionalProperties"); extra != s.end() && extra->is_object())
            out.push_back({&*extra, c.file});
    for (const char* combinator : {"allOf", "anyOf", "oneOf"})
        if (auto branches = s.find(combinator); branches != s.end() && branches->is_array())
            for (const Json& branch : *branches)
                for (const Cursor& child : children({&branch, c.file}, segment)) out.push_back(child);
    for (const char* branch : {"then", "else"})
        if (auto b = s.find(branch); b != s.end() && b->is_object())
            for (const Cursor& child : children({&*b, c.file}, segment)) out.push_back(child);
    return out;
}

SchemaRegistry::Cursor SchemaRegistry::walk(const std::string& key, const std::vector<std::string>& path) const
{
    const auto it = entries_.find(key);
    if (it == entries_.end()) return {};
    Cursor c{&document(it->second->file), it->second->file};
    for (const std::string& segment : path) {
        const auto next = children(c, segment);
        if (next.empty()) return {};
        c = next.front();
    }
    return c;
}

const Json* SchemaRegistry::subschemaAt(const std::string& key, const std::vector<std::string>& path) const
{
    return resolve(walk(key, path)).node;
}

const Json* SchemaRegistry::defaultAt(const std::string& key, const std::vector<std::string>& path) const
{
    const Cursor c = walk(key, path);
    // A default may sit beside a $ref ({"$ref": "...vec3", "default": [0, 0, 0]}): look before resolving.
    for (const Cursor& at : {c, resolve(c)}) {
        if (!at.node || !at.node->is_object()) continue;
        if (const auto d = at.node->find("default"); d != at.node->end()) return &*d;
    }
    return nullptr;
}

namespace {
std::vector<std::string> propertyNames(const Json& schema)
{
    std::vector<std::string> names;
    if (auto p = schema.find("properties"); p != schema.end())
        for (auto it = p->begin(); it != p->end(); ++it) names.push_back(it.key());
    return names;
}

// The JSON type name of a value, as a schema's "type" names it.
std::string typeName(const Json& v)
{
    if (v.is_object()) return "object";
    if (v.is_array()) return "array";
    if (v.is_string()) return "string";
    if (v.is_boolean()) return "boolean";
    if (v.is_number_integer()) return "integer";
    if (v.is_number()) return "number";
    return "null";
}

// For {"if": {"type": T}, "then": A, "else": B} (a camera, or a camera's name): the branch
// `value` takes; nullptr for any other schema.
const Json* typeBranch(const Json& schema, const Json& value)
{
    const auto test = schema.find("if");
    if (test == schema.end() || !test->is_object() || test->size() != 1 || !test->contains("type")) return nullptr;
    const Json& type = (*test)["type"];
    const bool match = type == typeName(value) || (type == "number" && value.is_number());
    const auto branch = schema.find(match ? "then" : "else");
    return branch == schema.end() ? nullptr : &*branch;
}

bool closedObject(const Json& schema)
{
    const auto extra = schema.find("additionalProperties");
    return extra != schema.end() && extra->is_boolean() && !extra->get<bool>() && !schema.contains("patternProperties");
}
}  // namespace

void SchemaRegistry::checkKeys(const Json& value, const Cursor& at, std::vector<std::string>& path,
                               std::vector<SchemaProblem>& out) const
{
    Cursor c = resolve(at);
    if (!c.node || !c.node->is_object()) return;
    if (const Json* branch = typeBranch(*c.node, value)) c = resolve({branch, c.file});
    if (!c.node || !c.node->is_object()) return;
    if (value.is_object()) {
        const auto names = propertyNames(*c.node);
        for (auto it = value.begin(); it != value.end(); ++it) {
            path.push_back(it.key());
            if (closedObject(*c.node) && std::find(names.begin(), names.end(), it.key()) == names.end()) {
                std::string message = "unknown key '" + it.key() + "'" + didYouMean(it.key(), names);
                if (!names.empty()) message += "; allowed: " + join(names, ", ");
                out.push_back({path, message});
            } else if (const auto next = children(c, it.key()); next.size() == 1) {
                checkKeys(it.value(), next.front(), path, out);
            }
            path.pop_back();
        }
    } else if (value.is_array()) {
        for (size_t i = 0; i < value.size(); ++i) {
            path.push_back(std::to_string(i));
            if (const auto next = children(c, path.back()); next.size() == 1) checkKeys(value[i], next.front(), path, out);
            path.pop_back();
        }
    }
}

namespace {
// The longest run of letters, digits and '_' in s.
size_t longestWord(const std::string& s)
{
    size_t longest = 0, run = 0;
    for (const char c : s) {
        run = std::isalnum(static_cast<unsigned char>(c)) || c == '_' ? run + 1 : 0;
        longest = std::max(longest, run);
    }
    return longest;
}
}  // namespace

// valijson matches "pattern" with std::regex, whose libstdc++ executor recurses once per
// character a loop like [a-z0-9_]+ takes in: a word of tens of thousands of characters
// overflows the stack. No name, id, type or path needs more than kMaxWord.
void SchemaRegistry::checkWords(const Json& value, std::vector<std::string>& path, std::vector<SchemaProblem>& out)
{
    constexpr size_t kMaxWord = 1024;
    auto check = [&](const std::string& s) {
        // valijson counts characters by reading UTF-8 lead bytes off a table: bytes that are
        // not UTF-8 (a file name from another system, a mangled file) would read past it.
        if (!isUtf8(s)) out.push_back({path, "the text is not valid UTF-8"});
        else if (const size_t n = longestWord(s); n > kMaxWord)
            out.push_back({path, "a word of " + std::to_string(n) + " characters (at most " + std::to_string(kMaxWord) + ")"});
    };
    if (value.is_string()) check(value.get_ref<const std::string&>());
    if (value.is_object())
        for (auto it = value.begin(); it != value.end(); ++it) {
            path.push_back(it.key());
            check(it.key());
            checkWords(it.value(), path, out);
            path.pop_back();
        }
    if (value.is_array())
        for (size_t i = 0; i < value.size(); ++i) {
            path.push_back(std::to_string(i));
            checkWords(value[i], path, out);
            path.pop_back();
        }
}

namespace {
std::string jsonTypeName(const Json& v)
{
    if (v.is_null()) return "null";
    if (v.is_boolean()) return "a boolean";
    if (v.is_number_integer() || v.is_number_unsigned()) return "an integer";
    if (v.is_number()) return "a number";
    if (v.is_string()) return "a string";
    if (v.is_array()) return "a list";
    return "a mapping";
}

std::string shortText(const Json& v)
{
    std::string text = v.is_string() ? "'" + v.get<std::string>() + "'" : v.dump();
    if (text.size() > 60) text = text.substr(0, 57) + "...";
    return text;
}

std::string expectedType(const Json& schema)
{
    const auto t = schema.find("type");
    if (t == schema.end()) return "another type";
    auto name = [](const std::string& s) {
        if (s == "object") return std::string("a mapping");
        if (s == "array") return std::string("a list");
        if (s == "integer") return std::string("an integer");
        return "a " + s;
    };
    if (t->is_string()) return name(t->get<std::string>());
    std::vector<std::string> names;
    for (const auto& x : *t) names.push_back(name(x.get<std::string>()));
    return join(names, " or ");
}

bool startsWith(const std::string& s, const char* prefix) { return s.rfind(prefix, 0) == 0; }

// A few words for one alternative of a oneOf: "an integer >= 0", "one of all, largest".
std::string summarize(const Json& branch)
{
    if (branch.contains("enum")) {
        std::vector<std::string> options;
        for (const auto& o : branch["enum"]) options.push_back(o.is_string() ? o.get<std::string>() : o.dump());
        return "one of " + join(options, ", ");
    }
    if (branch.contains("const")) return branch["const"].dump();
    std::string text = expectedType(branch);
    if (branch.contains("minimum")) text += " >= " + branch["minimum"].dump();
    if (branch.contains("maximum")) text += " <= " + branch["maximum"].dump();
    if (branch.contains("required"))
        for (const auto& key : branch["required"]) text += " with '" + key.get<std::string>() + "'";
    return text;
}
}  // namespace

// Rewrites valijson's terse descriptions into messages that quote the schema and the value.
std::string SchemaRegistry::explain(const std::string& key, const std::vector<std::string>& path,
                                    const std::string& description, const Json& root) const
{
    const Json* value = jsonAt(root, path);
    Cursor at = resolve(walk(key, path));
    if (value && at.node && at.node->is_object())
        if (const Json* branch = typeBranch(*at.node, *value)) at = resolve({branch, at.file});
    const Json* schema = at.node;
    if (!value || !schema || !schema->is_object()) return description;
    const Json& s = *schema;
    if (s.contains("oneOf") || s.contains("anyOf")) {
        std::vector<std::string> options;
        for (const Json& branch : s.contains("oneOf") ? s["oneOf"] : s["anyOf"])
            options.push_back(summarize(branch));
        return "expected " + join(options, ", or ") + "; got " + shortText(*value);
    }
    if (startsWith(description, "Value type not permitted"))
        return "expected " + expectedType(s) + ", got " + jsonTypeName(*value) + " " + shortText(*value);
    if (startsWith(description, "Failed to match against any enum values") && s.contains("enum")) {
        std::vector<std::string> options;
        for (const auto& o : s["enum"]) options.push_back(o.is_string() ? o.get<std::string>() : o.dump());
        std::string hint = value->is_string() ? didYouMean(value->get<std::string>(), options) : "";
        return shortText(*value) + " is not one of " + join(options, ", ") + hint;
    }
    if (startsWith(description, "Failed to match expected value set by 'const'") && s.contains("const"))
        return "expected " + shortText(s["const"]) + ", got " + shortText(*value);
    if (startsWith(description, "Expected number greater than or equal") && s.contains("minimum"))
        return shortText(*value) + " is below the minimum " + s["minimum"].dump();
    if (startsWith(description, "Expected number greater than") && s.contains("exclusiveMinimum"))
        return shortText(*value) + " must be greater than " + s["exclusiveMinimum"].dump();
    if (startsWith(description, "Expected number less than or equal") && s.contains("maximum"))
        return shortText(*value) + " is above the maximum " + s["maximum"].dump();
    if (startsWith(description, "Array should contain no fewer than") && s.contains("minItems"))
        return "expected at least " + s["minItems"].dump() + " items, got " + std::to_string(value->size());
    if (startsWith(description, "Array should contain no more than") && s.contains("maxItems"))
        return "expected at most " + s["maxItems"].dump() + " items, got " + std::to_string(value->size());
    if (startsWith(description, "Object should have no fewer than") && s.contains("minProperties"))
        return "expected at least " + s["minProperties"].dump() + " entries, got " + std::to_string(value->size());
    if (startsWith(description, "Failed to match regex") && s.contains("pattern"))
        return shortText(*value) + " does not match the pattern " + s["pattern"].get<std::string>();
    if (startsWith(description, "Missing required property")) {
        const size_t open = description.find('\'');
        const size_t close = description.rfind('\'');
        if (open != std::string::npos && close > open)
            return "missing required key '" + description.substr(open + 1, close - open - 1) + "'";
    }
    return description;
}

std::vector<SchemaProblem> SchemaRegistry::validate(const std::string& key, const Json& value) const
{
    const auto it = entries_.find(key);
    if (it == entries_.end()) throw RuntimeError("schema not loaded: " + key);
    std::vector<SchemaProblem> problems;
    std::vector<std::string> path;
    checkKeys(value, {&document(it->second->file), it->second->file}, path, problems);
    checkWords(value, path, problems);
    if (!problems.empty()) return problems;

    valijson::Validator validator;
    valijson::ValidationResults results;
    if (validator.validate(it->second->schema, valijson::adapters::NlohmannJsonAdapter(value), &results)) return {};
    valijson::ValidationResults::Error error;
    while (results.popError(error)) {
        SchemaProblem p;
        // Context reads "<root>", "[nodes]", "[ct]", ...: strip the brackets.
        for (size_t i = 1; i < error.context.size(); ++i) {
            std::string segment = error.context[i];
            if (segment.size() >= 2 && segment.front() == '[' && segment.back() == ']')
                segment = segment.substr(1, segment.size() - 2);
            p.path.push_back(segment);
        }
        p.message = explain(key, p.path, error.description, value);
        problems.push_back(std::move(p));
    }
    // The deepest problem is the most specific one; the outer ones only summarize it.
    std::stable_sort(problems.begin(), problems.end(),
                     [](const SchemaProblem& a, const SchemaProblem& b) { return a.path.size() > b.path.size(); });
    return problems;
}

}  // namespace mgr
