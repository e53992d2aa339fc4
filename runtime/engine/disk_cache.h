#pragma once
// Evaluated outputs kept on disk by content hash, so an expensive result (a segmentation, a
// phantom, a catalog) survives between runs. Each output is written by its value type's codec
// (runtime/engine/value_type.h); a node with an output whose type has none is not stored.
#include <cstdint>
#include <filesystem>
#include <optional>

#include "runtime/engine/port.h"

namespace mgr {

// $XDG_CACHE_HOME/mgr, else ~/.cache/mgr.
std::filesystem::path defaultCacheDir();

class DiskCache {
public:
    explicit DiskCache(std::filesystem::path dir);

    const std::filesystem::path& dir() const { return dir_; }
    // The outputs stored under `hash`, or nothing (missing, unreadable, from another format, or
    // of a type no longer registered).
    std::optional<Outputs> load(std::uint64_t hash) const;
    // Stores the outputs; returns false when one has a type without a codec, or on a write error.
    bool store(std::uint64_t hash, const Outputs& outputs) const;

private:
    std::filesystem::path fileFor(std::uint64_t hash) const;
    std::filesystem::path dir_;
};

}  // namespace mgr
