#include "ui/path_prompt.h"

#include <imgui.h>
#include <imgui_stdlib.h>

namespace fsot::ui {

void request_path(PathPrompt& prompt, std::string title, std::string initial_path, std::string hint,
                  std::function<Command(const std::string&)> make) {
    prompt.title = std::move(title);
    prompt.path = std::move(initial_path);
    prompt.hint = std::move(hint);
    prompt.make = std::move(make);
    prompt.open_requested = true;
}

void draw_path_prompt(PathPrompt& prompt, CommandQueue& commands) {
    const char* popup = "##path_prompt";
    if (prompt.open_requested) {
        ImGui::OpenPopup(popup);
        prompt.open_requested = false;
    }
    ImGui::SetNextWindowSize(ImVec2(520, 0), ImGuiCond_Always);
    const ImVec2 center = ImGui::GetMainViewport()->GetCenter();
    ImGui::SetNextWindowPos(center, ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
    if (!ImGui::BeginPopupModal(popup, nullptr,
                                ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoResize))
        return;
    ImGui::TextUnformatted(prompt.title.c_str());
    if (!prompt.hint.empty()) ImGui::TextDisabled("%s", prompt.hint.c_str());
    ImGui::Spacing();
    if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
    ImGui::SetNextItemWidth(-1);
    bool confirm = ImGui::InputText("##path", &prompt.path, ImGuiInputTextFlags_EnterReturnsTrue);
    ImGui::Spacing();
    const float w = 90;
    ImGui::SetCursorPosX(ImGui::GetWindowWidth() - 2 * w - ImGui::GetStyle().ItemSpacing.x -
                         ImGui::GetStyle().WindowPadding.x);
    confirm |= ImGui::Button("OK", ImVec2(w, 0));
    ImGui::SameLine();
    bool cancel = ImGui::Button("Cancel", ImVec2(w, 0)) ||
                  ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape));
    if (confirm && !prompt.path.empty() && prompt.make) {
        commands.push(prompt.make(prompt.path));
        ImGui::CloseCurrentPopup();
    } else if (cancel) {
        ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
}

}  // namespace fsot::ui
