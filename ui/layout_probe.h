#pragma once
#include <imgui.h>

#include <map>
#include <string>
#include <vector>

namespace fsot::ui {

// What a click on a recorded widget does, for tests that click every widget: plain widgets
// (buttons, checkboxes, combos, list rows, sliders, text fields), menu headers and items,
// and curve handles (which also take a right-click).
enum class WidgetKind { Widget, Menu, MenuItem, Handle };
const char* to_string(WidgetKind kind);

// Screen rectangles of named widgets ("classes.add_class", "curve.0.handle.1",
// "panel.points"), recorded while the UI is built. The app writes them to a file in
// --test-layout mode so that a test driving the real window with xdotool knows where to
// click; panels skip recording when given none. Names are stable across runs and frames:
// "<panel>.<what it is>", with class indices and spectrum ids where there are several.
class LayoutProbe {
  public:
    struct Rect {
        float x0, y0, x1, y1;
    };
    // Any rectangle (a panel, an image, a plot).
    void record(const std::string& name, ImVec2 min, ImVec2 max);
    // The last ImGui item as a clickable widget: its rectangle cut to what is visible (the
    // current clip rectangle); nothing when it is scrolled or clipped out of view.
    void record_widget(const std::string& name, WidgetKind kind = WidgetKind::Widget);
    // A clickable rectangle that is not the last item (curve handles, menu headers), cut to
    // the current clip rectangle unless `clip` is false (an open menu's header, drawn in the
    // menu bar while the menu's own window is current).
    void record_widget(const std::string& name, ImVec2 min, ImVec2 max, WidgetKind kind,
                       bool clip = true);
    void clear();

    const std::map<std::string, Rect>& rects() const { return rects_; }
    const std::map<std::string, WidgetKind>& widgets() const { return widgets_; }
    // Names recorded twice in one frame: a naming mistake that tests refuse.
    const std::vector<std::string>& duplicates() const { return duplicates_; }

  private:
    std::map<std::string, Rect> rects_;
    std::map<std::string, WidgetKind> widgets_;
    std::vector<std::string> duplicates_;
};

// Records the last item as widget `name` when there is a probe (panels get none outside
// --test-layout mode).
inline void probe_widget(LayoutProbe* probe, const std::string& name,
                         WidgetKind kind = WidgetKind::Widget) {
    if (probe) probe->record_widget(name, kind);
}

// "Two-class (paper)" -> "two_class_paper": names made of labels stay readable and stable.
std::string probe_slug(const std::string& label);

}  // namespace fsot::ui
