#pragma once
// Frames to a video file through Debian's ffmpeg (a child process fed raw RGBA on a pipe).
// The file appears whole or not at all: ffmpeg writes a temporary beside it, renamed at the end.
#include <cstdio>
#include <filesystem>
#include <functional>

#include "runtime/render/frame.h"

namespace mgr {

// .mp4, .webm, .mkv and .gif (any case) are videos.
bool isVideoFile(const std::filesystem::path& file);

// Writes `count` frames of `size`, `frame(k)` for k = 0 .. count-1, at `fps`. Throws IoError
// when ffmpeg is missing or fails, leaving no file; SceneError from `frame` passes through.
void writeVideo(const std::filesystem::path& file, glm::ivec2 size, double fps, int count, const std::function<Frame(int)>& frame);

}  // namespace mgr
