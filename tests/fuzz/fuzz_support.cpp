#include "tests/fuzz/fuzz_support.h"

#include <unistd.h>

#include <cstdlib>
#include <fstream>

namespace mgr::fuzz {

namespace fs = std::filesystem;

const fs::path& scratch()
{
    static const fs::path dir = [] {
        const fs::path d = fs::temp_directory_path() / ("mgr-fuzz-" + std::to_string(getpid()));
        fs::create_directories(d);
        std::atexit([] {
            std::error_code ec;
            fs::remove_all(fs::temp_directory_path() / ("mgr-fuzz-" + std::to_string(getpid())), ec);
        });
        return d;
    }();
    return dir;
}

fs::path writeScratch(const std::string& name, std::string_view bytes)
{
    const fs::path path = scratch() / name;
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    return path;
}

std::vector<std::pair<std::string, std::string>> parts(std::string_view data)
{
    std::vector<std::pair<std::string, std::string>> out{{"", ""}};
    constexpr std::string_view marker = "\n--- ";
    while (true) {
        const size_t at = data.find(marker);
        const size_t end = at == std::string_view::npos ? at : data.find('\n', at + marker.size());
        if (end == std::string_view::npos) {
            out.back().second += data;
            return out;
        }
        out.back().second += data.substr(0, at + 1);
        out.emplace_back(std::string(data.substr(at + marker.size(), end - at - marker.size())), "");
        data.remove_prefix(end + 1);
    }
}

void limitMemory() { setenv("MGR_MAX_MEMORY", "256M", 0); }

}  // namespace mgr::fuzz
