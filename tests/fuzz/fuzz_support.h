#pragma once
// Shared by the libFuzzer targets (docs/hardening.md). A target feeds its input to one of MGR's
// parsers; MGR's contract is that bad input ends in a SceneError or IoError (exit 2), so those
// are caught, and anything else (another exception, a crash, a sanitizer report) is a finding.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "runtime/engine/scene_error.h"

namespace mgr::fuzz {

// This process's own folder for files a parser must read from disk, made on first use.
const std::filesystem::path& scratch();

// Writes `bytes` to scratch() / name and returns the path.
std::filesystem::path writeScratch(const std::string& name, std::string_view bytes);

// The input split at marker lines "\n--- NAME\n": the text before the first marker under the
// name "", then each part under its marker's name. Lets one input hold a file and its sidecars.
std::vector<std::pair<std::string, std::string>> parts(std::string_view data);

// Keeps readers from allocating more than a fuzz run's memory budget allows.
void limitMemory();

template <class F> void expectClean(F&& f)
{
    try {
        f();
    } catch (const SceneError&) {
    } catch (const IoError&) {
    }
}

}  // namespace mgr::fuzz
