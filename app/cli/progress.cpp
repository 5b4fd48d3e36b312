#include "app/cli/progress.h"

#include <unistd.h>

#include <cstdio>

namespace fsot::cli {

ProgressBar::ProgressBar(std::uint64_t total)
    : total_(total),
      enabled_(::isatty(STDERR_FILENO) != 0),
      start_(std::chrono::steady_clock::now()),
      last_(start_) {}

void ProgressBar::update(std::uint64_t done) {
    if (!enabled_) return;
    auto now = std::chrono::steady_clock::now();
    if (done < total_ && now - last_ < std::chrono::milliseconds(100)) return;
    last_ = now;
    double elapsed = std::chrono::duration<double>(now - start_).count();
    double rate = elapsed > 0 ? done / elapsed : 0;
    double left = rate > 0 ? (total_ - done) / rate : 0;
    const int width = 30;
    int filled = total_ ? static_cast<int>(width * done / total_) : width;
    char bar[width + 1];
    for (int i = 0; i < width; ++i) bar[i] = i < filled ? '#' : '.';
    bar[width] = 0;
    std::fprintf(stderr, "\r[%s] %llu/%llu  %.0f it/s  %.1f s left   ", bar,
                 (unsigned long long)done, (unsigned long long)total_, rate, left);
    std::fflush(stderr);
}

void ProgressBar::finish() {
    if (enabled_) std::fprintf(stderr, "\n");
}

}  // namespace fsot::cli
