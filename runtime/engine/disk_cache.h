#pragma once
// Evaluated outputs kept on disk by content hash, so an expensive result (a segmentation, a
// phantom, a catalog) survives between runs. Volumes, label volumes, 2D images and catalogs are
// stored; a node with any other output is not.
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
    // The outputs stored under `hash`, or nothing (missing, unreadable or from another format).
    std::optional<Outputs> load(std::uint64_t hash) const;
    // Stores what it can; returns false when an output has a type it does not store.
    bool store(std::uint64_t hash, const Outputs& outputs) const;

private:
    std::filesystem::path fileFor(std::uint64_t hash) const;
    std::filesystem::path dir_;
};

}  // namespace mgr
