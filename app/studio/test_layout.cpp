#include "app/studio/test_layout.h"

#include <nlohmann/json.hpp>

#include "core/atomic_file.h"

namespace fsot::studio {

void write_test_layout(const std::string& path, const ui::LayoutProbe& probe, const Window& window,
                       long frame, const TestLayoutState& state) {
    nlohmann::json j;
    int x = 0, y = 0, w = 0, h = 0;
    window.client_rect(&x, &y, &w, &h);
    j["frame"] = frame;
    j["window"] = {{"x", x}, {"y", y}, {"width", w}, {"height", h}};
    j["rects"] = nlohmann::json::object();
    for (const auto& [name, r] : probe.rects()) j["rects"][name] = {r.x0, r.y0, r.x1, r.y1};
    j["widgets"] = nlohmann::json::object();
    for (const auto& [name, kind] : probe.widgets()) j["widgets"][name] = ui::to_string(kind);
    j["duplicates"] = probe.duplicates();
    j["state"] = {{"scene", state.scene},
                  {"undo_depth", state.undo_depth},
                  {"modified", state.modified},
                  {"running", state.running},
                  {"popup", state.popup},
                  {"modal", state.modal},
                  {"selected_class", state.selected_class},
                  {"typing", state.typing},
                  {"shown_running", state.shown_running},
                  {"shown_since_frame", state.shown_since_frame},
                  {"mouse_press_frame", state.mouse_press_frame},
                  {"mouse_release_frame", state.mouse_release_frame},
                  {"frame_start", state.frame_start}};
    // Atomic, so that a test polling the file never reads half of it.
    write_file_atomically(path, [&](std::ostream& out) { out << j.dump(1) << "\n"; });
}

}  // namespace fsot::studio
