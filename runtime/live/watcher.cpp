#include "runtime/live/watcher.h"

#include <sys/inotify.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "runtime/engine/scene_error.h"

namespace mgr {

namespace fs = std::filesystem;

namespace {
// Written and closed, renamed into place, created, removed or renamed away, touched.
constexpr std::uint32_t kEvents = IN_CLOSE_WRITE | IN_MOVED_TO | IN_CREATE | IN_DELETE | IN_MOVED_FROM | IN_ATTRIB;
}  // namespace

fs::path watchKey(const fs::path& file) { return fs::absolute(file).lexically_normal(); }

FileWatcher::FileWatcher() : fd_(inotify_init1(IN_NONBLOCK | IN_CLOEXEC))
{
    if (fd_ < 0) throw RuntimeError(std::string("cannot watch files: inotify: ") + std::strerror(errno));
}

FileWatcher::~FileWatcher() { close(fd_); }

void FileWatcher::watch(const std::vector<fs::path>& files)
{
    files_.clear();
    std::set<fs::path> folders;
    for (const auto& f : files) {
        const fs::path key = watchKey(f);
        files_.insert(key);
        folders.insert(key.parent_path());
    }
    for (auto it = folders_.begin(); it != folders_.end();) {
        if (folders.count(it->first)) {
            ++it;
            continue;
        }
        inotify_rm_watch(fd_, it->second);
        byDescriptor_.erase(it->second);
        it = folders_.erase(it);
    }
    for (const auto& folder : folders) {
        if (folders_.count(folder)) continue;
        const int wd = inotify_add_watch(fd_, folder.c_str(), kEvents);
        if (wd < 0) continue;  // a folder that does not exist: the scene reports the missing file
        folders_[folder] = wd;
        byDescriptor_[wd] = folder;
    }
}

std::vector<fs::path> FileWatcher::changes()
{
    std::set<fs::path> changed;
    alignas(inotify_event) char buffer[16384];
    for (;;) {
        const ssize_t n = read(fd_, buffer, sizeof buffer);
        if (n <= 0) break;  // EAGAIN: nothing more
        for (ssize_t at = 0; at < n;) {
            const auto* e = reinterpret_cast<const inotify_event*>(buffer + at);
            at += static_cast<ssize_t>(sizeof(inotify_event) + e->len);
            const auto folder = byDescriptor_.find(e->wd);
            if (folder == byDescriptor_.end() || e->len == 0) continue;
            const fs::path file = folder->second / e->name;
            if (files_.count(file)) changed.insert(file);
        }
    }
    return {changed.begin(), changed.end()};
}

}  // namespace mgr
