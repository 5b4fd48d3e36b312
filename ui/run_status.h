#pragma once
#include <cstddef>
#include <cstdint>
#include <string>

namespace fsot::ui {

// What the panels show about the running optimization; filled by the app from the optimizer
// worker's latest snapshot and status each frame.
struct RunStatus {
    bool running = false;
    bool has_optimizer = false;
    std::uint64_t iteration = 0;
    std::uint64_t target_iterations = 0;  // N: the scene's iteration count
    bool stop_at_target = true;           // the run pauses at N (else it runs on)
    double seconds_left = -1;             // to N at the current rate; < 0 unknown or past N
    // The convergence rule (app/studio/convergence_rule.h) on the error shown.
    bool convergence_known = false, converged = false;
    double improvement = 0;  // relative, over the window
    std::uint64_t convergence_window = 0;
    const char* error_name = "sliced loss";
    double iterations_per_second = 0;
    double displacement = 0;  // RMS point displacement of the last iteration
    bool has_loss = false;
    bool loss_unavailable =
        false;        // pixel-coordinate scenes: the loss is defined for index classes
    double loss = 0;  // the sliced loss of paper eq. 7: the error shown
    double optimize_seconds = 0;
    std::size_t points = 0;
    std::string backend;
    bool drawn_from_device = false;  // the points on screen came through CUDA-OpenGL interop
    double budget_ms = 16;
    double frames_per_second = 0;
    double frame_ms = 0;
};

}  // namespace fsot::ui
