#include "runtime/glsl/fragment_cache.h"

#include <map>
#include <mutex>

#include "runtime/base/hash.h"

namespace mgr {

namespace fs = std::filesystem;

namespace {
std::mutex mutex;
std::map<std::string, std::pair<std::uint64_t, std::shared_ptr<const FragmentDef>>> cache;
std::map<std::string, std::pair<std::uint64_t, std::shared_ptr<const TemplateDef>>> templates;
}  // namespace

std::shared_ptr<const FragmentDef> cachedFragment(const fs::path& file)
{
    const std::uint64_t stamp = fileStamp(file);
    std::lock_guard<std::mutex> lock(mutex);
    auto& entry = cache[file.string()];
    if (!entry.second || entry.first != stamp) entry = {stamp, std::make_shared<FragmentDef>(FragmentDef::parse(file))};
    return entry.second;
}

std::shared_ptr<const FragmentDef> cachedInlineFragment(const std::string& text, const fs::path& name)
{
    const std::uint64_t key = Hasher().add(text).value();
    std::lock_guard<std::mutex> lock(mutex);
    auto& entry = cache["inline:" + hashHex(key) + ":" + name.string()];
    if (!entry.second) entry = {key, std::make_shared<FragmentDef>(FragmentDef::parseText(text, name))};
    return entry.second;
}

std::shared_ptr<const TemplateDef> cachedTemplate(const fs::path& file)
{
    const std::uint64_t stamp = fileStamp(file);
    std::lock_guard<std::mutex> lock(mutex);
    auto& entry = templates[file.string()];
    if (!entry.second || entry.first != stamp) entry = {stamp, std::make_shared<const TemplateDef>(TemplateDef::load(file))};
    return entry.second;
}

}  // namespace mgr
