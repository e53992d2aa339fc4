#include "runtime/base/progress.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace mgr {

Progress::Progress(std::string what, double total)
    : what_(std::move(what)), total_(std::max(total, 1e-9)), terminal_(isatty(2)), start_(std::chrono::steady_clock::now()),
      last_(start_)
{
}

Progress::~Progress()
{
    if (drawn_) std::fprintf(stderr, "\r%*s\r", 72, "");
}

void Progress::advance(double amount)
{
    done_ += amount;
    if (!terminal_) return;
    const auto now = std::chrono::steady_clock::now();
    // Only once it has taken a second, and at most ten times a second.
    if (now - start_ < std::chrono::seconds(1) || now - last_ < std::chrono::milliseconds(100)) return;
    last_ = now;
    draw();
}

void Progress::draw()
{
    const double f = std::clamp(done_ / total_, 0.0, 1.0);
    const int width = 30, filled = static_cast<int>(f * width);
    std::fprintf(stderr, "\r%-24.24s [%.*s%*s] %3d%%", what_.c_str(), filled, "##############################", width - filled,
                 "", static_cast<int>(100 * f));
    std::fflush(stderr);
    drawn_ = true;
}

}  // namespace mgr
