#pragma once
#include <memory>

#include "app/studio/studio_context.h"
#include "app/studio/studio_options.h"
#include "app/studio/window.h"

namespace fsot::studio {

// The window and the frame loop. One loop serves interactive, headless (--frames,
// --screenshot) and benchmark (--bench-frames) runs.
class StudioApp {
  public:
    explicit StudioApp(const StudioOptions& options);
    int run();

  private:
    void frame();
    // Builds the frame's UI again after its commands ran (the frame then shows them).
    void rebuild_ui();
    void run_headless();
    void run_benchmark();
    void take_screenshot(const std::string& path);
    // How long the next frame may wait for an event: 0 while anything moves or may move.
    double idle_wait() const;
    bool input_this_frame(bool keys_or_drops) const;

    StudioOptions options_;
    std::unique_ptr<Window> window_;
    std::unique_ptr<StudioContext> context_;  // after the window: it needs the GL context
    long frame_index_ = 0;
    int busy_frames_ = 0;  // frames to draw before the loop may idle again
    double last_frame_start_ = 0;
    // For --test-layout: the latest frames that saw a press and a release, and when the
    // Play/Pause state the frames show last changed.
    long mouse_press_frame_ = -1, mouse_release_frame_ = -1, shown_since_frame_ = 0;
    bool shown_running_ = false;
};

// The scene the studio starts with: --scene, else --preset, else the default preset, with
// --backend and --points applied. A scene that fails to load is reported in the app, which
// starts on the default preset instead.
Scene initial_scene(const StudioOptions& options, std::string* path, std::string* error);

}  // namespace fsot::studio
