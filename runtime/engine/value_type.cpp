#include "runtime/engine/value_type.h"

#include <algorithm>

#include "runtime/engine/scene_error.h"

namespace mgr {

ValueTypeRegistry& ValueTypeRegistry::instance()
{
    static ValueTypeRegistry registry;
    return registry;
}

void ValueTypeRegistry::add(ValueTypeDef def)
{
    if (find(def.type)) throw RuntimeError(std::string("value type registered twice: ") + def.type.name());
    types_.push_back(std::make_unique<ValueTypeDef>(std::move(def)));
}

const ValueTypeDef* ValueTypeRegistry::find(PortType type) const
{
    for (const auto& t : types_)
        if (t->type == type) return t.get();
    return nullptr;
}

const ValueTypeDef* ValueTypeRegistry::find(const std::string& name) const
{
    for (const auto& t : types_)
        if (name == t->type.name()) return t.get();
    return nullptr;
}

std::vector<const ValueTypeDef*> ValueTypeRegistry::all() const
{
    std::vector<const ValueTypeDef*> out;
    for (const auto& t : types_) out.push_back(t.get());
    std::sort(out.begin(), out.end(), [](auto* a, auto* b) { return a->type < b->type; });
    return out;
}

const ValueTypeDef& valueType(PortType type)
{
    if (const ValueTypeDef* def = ValueTypeRegistry::instance().find(type)) return *def;
    throw RuntimeError(std::string("value type '") + type.name() + "' is not registered");
}

std::optional<PortType> portTypeFromName(const std::string& name)
{
    if (const ValueTypeDef* def = ValueTypeRegistry::instance().find(name)) return def->type;
    return std::nullopt;
}

std::vector<std::string> valueTypeNames(const std::function<bool(const ValueTypeDef&)>& which)
{
    std::vector<std::string> out;
    for (const ValueTypeDef* def : ValueTypeRegistry::instance().all())
        if (which(*def)) out.push_back(def->type.name());
    return out;
}

namespace codec {

void putString(std::ostream& out, const std::string& s)
{
    put<std::uint32_t>(out, static_cast<std::uint32_t>(s.size()));
    out.write(s.data(), static_cast<std::streamsize>(s.size()));
}

void putBytes(std::ostream& out, const void* data, std::uint64_t bytes)
{
    put<std::uint64_t>(out, bytes);
    out.write(static_cast<const char*>(data), static_cast<std::streamsize>(bytes));
}

void checkStream(const std::istream& in)
{
    if (!in) throw IoError("truncated cache file");
}

std::string getString(std::istream& in)
{
    const auto n = get<std::uint32_t>(in);
    if (n > (1u << 20)) throw IoError("corrupt cache file");
    std::string s(n, '\0');
    in.read(s.data(), n);
    checkStream(in);
    return s;
}

}  // namespace codec

}  // namespace mgr
