#include "app/studio/shortcuts.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>

namespace fsot::studio {

void handle_shortcuts(StudioContext& c, const std::vector<Window::KeyPress>& presses) {
    auto& q = c.commands;
    // A screenshot may show an open menu or dialog: F12 works everywhere.
    for (const Window::KeyPress& p : presses)
        if (p.key == GLFW_KEY_F12) q.push(ui::SaveScreenshot{""});
    if (ImGui::GetIO().WantTextInput || ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId)) return;
    for (const Window::KeyPress& p : presses) {
        const bool ctrl = p.mods & GLFW_MOD_CONTROL, shift = p.mods & GLFW_MOD_SHIFT;
        if (ctrl) {
            switch (p.key) {
            case GLFW_KEY_Z:
                q.push(shift ? ui::Command(ui::Redo{}) : ui::Command(ui::Undo{}));
                break;
            case GLFW_KEY_Y: q.push(ui::Redo{}); break;
            case GLFW_KEY_S:
                if (shift)
                    c.ui.files.ask(
                        ui::save_scene_request(c.document.path(), c.document.scene().name));
                else
                    q.push(ui::SaveScene{""});
                break;
            case GLFW_KEY_N: q.push(ui::NewScene{}); break;
            case GLFW_KEY_Q: q.push(ui::Quit{}); break;
            case GLFW_KEY_O: c.ui.files.ask(ui::open_scene_request()); break;
            case GLFW_KEY_E:
                c.ui.files.ask(ui::export_points_request(c.document.scene().name));
                break;
            }
            continue;
        }
        switch (p.key) {
        case GLFW_KEY_SPACE: q.push(ui::Transport{ui::TransportAction::TogglePlay}); break;
        case GLFW_KEY_S: q.push(ui::Transport{ui::TransportAction::Step}); break;
        case GLFW_KEY_R: q.push(ui::Transport{ui::TransportAction::Reset}); break;
        case GLFW_KEY_F: c.ui.points.camera = ui::PointViewCamera{}; break;
        case GLFW_KEY_T:
            c.ui.points.tiled = !c.ui.points.tiled;
            c.ui.points.camera = ui::PointViewCamera{};
            break;
        case GLFW_KEY_F1: c.ui.menu.show_keys = !c.ui.menu.show_keys; break;
        }
    }
}

}  // namespace fsot::studio
