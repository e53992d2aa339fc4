#include "runtime/render/video.h"

#include <sys/wait.h>

#include <csignal>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "runtime/base/paths.h"
#include "runtime/engine/scene_error.h"

namespace mgr {

namespace fs = std::filesystem;

namespace {

std::string lowerExtension(const fs::path& file)
{
    std::string ext = file.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext;
}

// A path as one shell word.
std::string shellQuoted(const std::string& s)
{
    std::string out = "'";
    for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out + "'";
}

bool haveFfmpeg() { return std::system("command -v ffmpeg >/dev/null 2>&1") == 0; }

std::string ffmpegCommand(const fs::path& temp, glm::ivec2 size, double fps)
{
    const std::string ext = lowerExtension(temp);
    // H.264 and VP9 want even sizes and 4:2:0 for players; a GIF gets its own palette.
    std::string codec = ext == ".gif" ? "-vf " + shellQuoted("split[a][b];[a]palettegen[p];[b][p]paletteuse")
                                      : "-vf " + shellQuoted("pad=ceil(iw/2)*2:ceil(ih/2)*2") + " -pix_fmt yuv420p";
    if (ext == ".mp4" || ext == ".mkv") codec += " -c:v libx264 -crf 18";
    if (ext == ".webm") codec += " -c:v libvpx-vp9 -crf 24 -b:v 0";
    return "ffmpeg -hide_banner -loglevel error -y -f rawvideo -pix_fmt rgba -s " + std::to_string(size.x) + "x" +
           std::to_string(size.y) + " -r " + std::to_string(fps) + " -i - " + codec + " " + shellQuoted(temp.string());
}

std::vector<unsigned char> rgba8(const Frame& frame)
{
    std::vector<unsigned char> out(frame.rgba.size());
    for (size_t i = 0; i < out.size(); ++i)
        out[i] = static_cast<unsigned char>(std::lround(std::clamp(frame.rgba[i], 0.0f, 1.0f) * 255.0f));
    return out;
}

}  // namespace

bool isVideoFile(const fs::path& file)
{
    const std::string ext = lowerExtension(file);
    return ext == ".mp4" || ext == ".webm" || ext == ".mkv" || ext == ".gif";
}

void writeVideo(const fs::path& file, glm::ivec2 size, double fps, int count, const std::function<Frame(int)>& frame)
{
    if (!haveFfmpeg()) throw IoError("'" + file.string() + "': writing a video needs ffmpeg (the Debian package ffmpeg); or write .png frames");
    writeThroughTemporary(file, [&](const fs::path& temp) {
        // A failing ffmpeg closes the pipe: a write error, not a SIGPIPE that ends MGR.
        struct IgnorePipe {
            void (*previous)(int) = std::signal(SIGPIPE, SIG_IGN);
            ~IgnorePipe() { std::signal(SIGPIPE, previous); }
        } ignore;
        FILE* pipe = popen(ffmpegCommand(temp, size, fps).c_str(), "w");
        if (!pipe) throw IoError("'" + file.string() + "': cannot start ffmpeg");
        bool written = true;
        try {
            for (int k = 0; k < count && written; ++k) {
                const Frame f = frame(k);
                if (f.size != size) throw RuntimeError("video frames of different sizes");
                const auto bytes = rgba8(f);
                written = std::fwrite(bytes.data(), 1, bytes.size(), pipe) == bytes.size();
            }
        } catch (...) {
            pclose(pipe);
            throw;
        }
        const int status = pclose(pipe);
        if (!written || status == -1 || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
            throw IoError("'" + file.string() + "': ffmpeg failed to write the video (exit status " + std::to_string(status) + ")");
    });
}

}  // namespace mgr
