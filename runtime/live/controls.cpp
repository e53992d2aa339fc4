#include "runtime/live/controls.h"

#include <algorithm>

#include "runtime/base/text.h"

namespace mgr {

namespace {

std::optional<double> number(const Json& schema, const char* key)
{
    const auto it = schema.find(key);
    return it != schema.end() && it->is_number() ? std::optional<double>(it->get<double>()) : std::nullopt;
}

std::string hint(const Json& schema) { return schema.value("x-mgr-ui", std::string()); }

// A list of 2 to 4 numbers: a color if its items are in [0, 1] or the hint says so.
bool smallVector(const Json& s, int& size)
{
    if (s.value("type", "") != "array" || !s.contains("items") || !s["items"].is_object()) return false;
    if (s["items"].value("type", "") != "number") return false;
    size = s.value("maxItems", 0);
    return size >= 2 && size <= 4;
}

bool unitItems(const Json& s)
{
    const Json& items = s["items"];
    return number(items, "minimum") == 0.0 && number(items, "maximum") == 1.0;
}

class Builder {
public:
    Builder(const Scene& scene, const SchemaRegistry& schemas, const NodeSpec& node)
        : scene_(scene), schemas_(schemas), node_(node), ports_(portsOf(node, scene))
    {
    }

    void walk(const std::vector<std::string>& path, std::vector<Control>& out) const
    {
        const Json* schema = schemas_.subschemaAt(node_.schemaKey, path);
        if (!schema || !schema->contains("properties")) return;
        for (auto it = (*schema)["properties"].begin(); it != (*schema)["properties"].end(); ++it) {
            if (path.empty() && (it.key() == "type" || it.key() == "doc")) continue;
            std::vector<std::string> sub = path;
            sub.push_back(it.key());
            add(sub, out);
        }
    }

private:
    void add(const std::vector<std::string>& path, std::vector<Control>& out) const
    {
        const Json* s = schemas_.subschemaAt(node_.schemaKey, path);
        if (!s || !s->is_object()) return;
        Control c;
        c.key = join(path, ".");
        c.doc = s->value("description", "");
        if (const Json* v = jsonAt(node_.params, path)) c.value = *v;
        else if (const Json* d = schemas_.defaultAt(node_.schemaKey, path)) c.value = *d;
        if (const InputDecl* in = input(c.key)) {
            if (in->arity == Arity::Many) return;
            c.kind = ControlKind::Choice;
            c.options = references(*in);
        } else if (std::count(node_.def->fileParams.begin(), node_.def->fileParams.end(), c.key)) {
            c.kind = ControlKind::Text;
        } else if (hint(*s) == "curve") {
            c.kind = ControlKind::Curve;
        } else if (hint(*s) == "transform") {
            c.kind = ControlKind::Transform;
        } else if (s->value("type", "") == "object" && s->contains("properties")) {
            // An optional block the scene leaves out, with fields it cannot do without (image.volume's
            // raw layout): a control for one field would only make the scene invalid.
            if (!jsonAt(node_.params, path) && s->contains("required") && !(*s)["required"].empty()) return;
            walk(path, out);
            return;
        } else if (s->contains("enum")) {
            c.kind = ControlKind::Choice;
            for (const Json& o : (*s)["enum"]) c.options.push_back(o.is_string() ? o.get<std::string>() : o.dump());
        } else if (s->value("type", "") == "number" || s->value("type", "") == "integer") {
            c.kind = s->value("type", "") == "number" ? ControlKind::Number : ControlKind::Integer;
            c.min = number(*s, "minimum");
            if (!c.min) c.min = number(*s, "exclusiveMinimum");
            c.max = number(*s, "maximum");
            c.logScale = hint(*s) == "log";
        } else if (s->value("type", "") == "boolean") {
            c.kind = ControlKind::Toggle;
        } else if (smallVector(*s, c.size)) {
            const bool color = hint(*s) == "color" || (unitItems(*s) && c.size >= 3);
            c.kind = color ? ControlKind::Color : ControlKind::Vector;
        } else {
            c.kind = ControlKind::Text;
        }
        // Nothing written and no default: text has nothing to show, and a number would show a 0
        // the node never uses (image.labels' layer of a plain label map).
        const bool numeric = c.kind == ControlKind::Number || c.kind == ControlKind::Integer;
        if ((c.kind == ControlKind::Text || numeric) && c.value.is_null()) return;
        out.push_back(std::move(c));
    }

    const InputDecl* input(const std::string& key) const
    {
        for (const auto& in : ports_.inputs)
            if (in.key == key) return &in;
        return nullptr;
    }

    // Every other node's output this input accepts: "id" for a node's first output of a data
    // type, "id.port" for values with a GLSL type (fragment outputs, as scenes write them).
    std::vector<std::string> references(const InputDecl& in) const
    {
        std::vector<std::string> out;
        for (const auto& other : scene_.nodes) {
            if (other.id == node_.id) continue;
            NodePorts ports;
            try {
                ports = portsOf(other, scene_);
            } catch (const std::exception&) {
                continue;
            }
            for (size_t k = 0; k < ports.outputs.size(); ++k) {
                const OutputDecl& o = ports.outputs[k];
                if (std::find(in.accepts.begin(), in.accepts.end(), o.type) == in.accepts.end()) continue;
                if (!in.valueType.empty() && !o.valueType.empty() && in.valueType != o.valueType) continue;
                out.push_back(k == 0 && o.valueType.empty() ? other.id : other.id + "." + o.name);
            }
        }
        return out;
    }

    const Scene& scene_;
    const SchemaRegistry& schemas_;
    const NodeSpec& node_;
    NodePorts ports_;
};

}  // namespace

std::vector<NodeControls> controlsOf(const Scene& scene, const SchemaRegistry& schemas)
{
    std::vector<NodeControls> out;
    for (const auto& node : scene.nodes) {
        NodeControls n{node.id, node.type, {}};
        Builder(scene, schemas, node).walk({}, n.controls);
        out.push_back(std::move(n));
    }
    return out;
}

}  // namespace mgr
