#include "ui/unsaved_prompt.h"

#include <imgui.h>

#include "ui/widgets.h"

namespace fsot::ui {
namespace {
constexpr const char* kPopup = "Unsaved changes";
}

void ask_unsaved(UnsavedPromptState& state, std::string scene, std::string action) {
    state.scene = std::move(scene);
    state.action = std::move(action);
    state.open_requested = true;
}

void unsaved_prompt(UnsavedPromptState& state, CommandQueue& commands, LayoutProbe* probe) {
    if (state.open_requested) {
        ImGui::OpenPopup(kPopup);
        state.open_requested = false;
    }
    ImGui::SetNextWindowPos(ImGui::GetMainViewport()->GetCenter(), ImGuiCond_Appearing,
                            ImVec2(0.5f, 0.5f));
    if (!ImGui::BeginPopupModal(
            kPopup, nullptr, ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings))
        return;
    ImGui::Text("Save the changes to %s before %s?", state.scene.c_str(), state.action.c_str());
    ImGui::TextDisabled("Your edits are lost if you don't save them.");
    ImGui::Spacing();
    const float w = ImGui::GetFontSize() * 7;
    auto choose = [&](const char* label, UnsavedChoice choice, const char* name, bool accent) {
        const bool pressed =
            accent ? accent_button(label, ImVec2(w, 0)) : ImGui::Button(label, ImVec2(w, 0));
        probe_widget(probe, name);
        if (!pressed) return;
        commands.push(ResolveUnsaved{choice});
        ImGui::CloseCurrentPopup();
    };
    choose("Save", UnsavedChoice::Save, "dialog.save", true);
    ImGui::SameLine();
    choose("Don't save", UnsavedChoice::Discard, "dialog.discard", false);
    ImGui::SameLine();
    choose("Cancel", UnsavedChoice::Cancel, "dialog.cancel", false);
    if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) {
        commands.push(ResolveUnsaved{UnsavedChoice::Cancel});
        ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
}

}  // namespace fsot::ui
