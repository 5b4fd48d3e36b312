#pragma once
#include <chrono>
#include <cstdint>

namespace fsot::cli {

// A one-line progress bar on stderr with iterations per second and time left; silent unless
// stderr is a terminal.
class ProgressBar {
  public:
    explicit ProgressBar(std::uint64_t total);
    void update(std::uint64_t done);
    void finish();

  private:
    std::uint64_t total_;
    bool enabled_;
    std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace fsot::cli
