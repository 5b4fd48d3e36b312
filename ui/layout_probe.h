#pragma once
#include <imgui.h>

#include <map>
#include <string>

namespace fsot::ui {

// Screen rectangles of named widgets ("curve.0.point.1", "panel.Points"), recorded while the
// UI is built. The app writes them to a file in --test-layout mode so that a test driving the
// real window with xdotool knows where to click; panels skip recording when given none.
class LayoutProbe {
  public:
    struct Rect {
        float x0, y0, x1, y1;
    };
    void record(const std::string& name, ImVec2 min, ImVec2 max) {
        rects_[name] = {min.x, min.y, max.x, max.y};
    }
    void clear() { rects_.clear(); }
    const std::map<std::string, Rect>& rects() const { return rects_; }

  private:
    std::map<std::string, Rect> rects_;
};

}  // namespace fsot::ui
