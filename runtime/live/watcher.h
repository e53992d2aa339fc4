#pragma once
// Which of a set of files changed, through inotify on their folders: a folder watch also sees
// an editor that saves by writing a new file and renaming it over the old one (the old file's
// own watch would die with it).
#include <filesystem>
#include <map>
#include <set>
#include <vector>

namespace mgr {

class FileWatcher {
public:
    FileWatcher();  // throws RuntimeError if inotify is unavailable
    ~FileWatcher();
    FileWatcher(const FileWatcher&) = delete;
    FileWatcher& operator=(const FileWatcher&) = delete;

    // Replaces the watched set. Files that do not exist yet are watched for their creation.
    void watch(const std::vector<std::filesystem::path>& files);
    // The watched files written, replaced, created, removed or touched since the last call;
    // never blocks.
    std::vector<std::filesystem::path> changes();

private:
    int fd_ = -1;
    std::map<std::filesystem::path, int> folders_;  // folder -> watch descriptor
    std::map<int, std::filesystem::path> byDescriptor_;
    std::set<std::filesystem::path> files_;
};

// Absolute and without "." or "..": how watched files are compared.
std::filesystem::path watchKey(const std::filesystem::path& file);

}  // namespace mgr
