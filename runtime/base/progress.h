#pragma once
// A progress bar on the terminal for work that takes more than a second: silent when stderr
// is not a terminal (CI logs, pipes) and for anything quicker.
#include <chrono>
#include <string>

namespace mgr {

class Progress {
public:
    Progress(std::string what, double total);
    ~Progress();
    Progress(const Progress&) = delete;
    Progress& operator=(const Progress&) = delete;
    void advance(double amount = 1.0);

private:
    void draw();
    std::string what_;
    double total_, done_ = 0;
    bool terminal_;
    bool drawn_ = false;
    std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace mgr
