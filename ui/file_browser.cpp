#include "ui/file_browser.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include "ui/widgets.h"

namespace fsot::ui {
namespace {

namespace fs = std::filesystem;
constexpr const char* kPopup = "##file_browser";

bool is_folder(const std::string& path) {
    std::error_code ec;
    return fs::is_directory(path, ec);
}

bool is_file(const std::string& path) {
    std::error_code ec;
    return fs::is_regular_file(path, ec);
}

std::string join(const std::string& folder, const std::string& name) {
    return (fs::path(folder) / name).lexically_normal().string();
}

std::string with_slash(const std::string& folder) {
    return !folder.empty() && folder.back() == '/' ? folder : folder + "/";
}

// Lists `folder`; a save keeps the file name typed so far.
void enter_folder(FileBrowserState& s, const std::string& folder) {
    s.folder = fs::path(folder).lexically_normal().string();
    if (s.folder.size() > 1 && s.folder.back() == '/') s.folder.pop_back();
    const std::string name =
        s.request.mode == FileRequest::Mode::Save ? fs::path(s.path).filename().string() : "";
    s.path = name.empty() ? with_slash(s.folder) : join(s.folder, name);
    s.problem.clear();
    s.replace_armed.clear();
}

// Tab: the typed path's last part completed against its folder.
int complete(ImGuiInputTextCallbackData* data) {
    if (data->EventFlag != ImGuiInputTextFlags_CallbackCompletion) return 0;
    auto* s = static_cast<FileBrowserState*>(data->UserData);
    const std::string typed(data->Buf, std::size_t(data->BufTextLen));
    const std::string done =
        complete_path(resolve_in_folder(s->folder, typed), s->request.extensions);
    if (done != typed) {
        data->DeleteChars(0, data->BufTextLen);
        data->InsertChars(0, done.c_str());
    }
    return 0;
}

// Returns true when the dialog should close with `path` chosen.
bool confirm(FileBrowserState& s) {
    const std::string path = resolve_in_folder(s.folder, s.path);
    if (is_folder(path)) {
        enter_folder(s, path);
        return false;
    }
    if (s.request.mode == FileRequest::Mode::Open) {
        if (!is_file(path)) {
            s.problem = "no file '" + path + "'";
            return false;
        }
    } else {
        s.problem = save_path_problem(path);
        if (!s.problem.empty()) return false;
        if (is_file(path) && s.replace_armed != path) {
            s.replace_armed = path;
            s.problem =
                "'" + fs::path(path).filename().string() + "' exists: Save again to replace it";
            return false;
        }
    }
    s.path = path;
    return true;
}

void listing(FileBrowserState& s, bool* chosen, LayoutProbe* probe) {
    if (s.listed != s.folder) {
        s.entries = list_folder(s.folder, s.request.extensions);
        s.listed = s.folder;
    }
    const float h = ImGui::GetTextLineHeightWithSpacing() * 14;
    ImGui::BeginChild("##entries", ImVec2(0, h), true);
    std::vector<std::string> slugs;
    std::string enter;
    for (const FolderEntry& e : s.entries) {
        const std::string label = e.name + (e.is_folder ? "/" : "");
        const std::string full = join(s.folder, e.name);
        const bool selected = !e.is_folder && resolve_in_folder(s.folder, s.path) == full;
        if (ImGui::Selectable(label.c_str(), selected, ImGuiSelectableFlags_AllowDoubleClick)) {
            if (e.is_folder) {
                enter = full;
            } else {
                s.path = full;
                s.problem.clear();
                if (ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left)) *chosen = confirm(s);
            }
        }
        std::string slug = probe_slug(e.name);
        if (std::find(slugs.begin(), slugs.end(), slug) != slugs.end())
            slug += "_" + std::to_string(slugs.size());
        slugs.push_back(slug);
        probe_widget(probe, "dialog.entry." + slug);
    }
    if (s.entries.empty()) ImGui::TextDisabled("(nothing here that this dialog accepts)");
    ImGui::EndChild();
    if (!enter.empty()) enter_folder(s, enter);
}

}  // namespace

std::string resolve_in_folder(const std::string& folder, const std::string& typed) {
    fs::path p(typed);
    if (typed.empty()) return folder;
    if (typed[0] == '~') {
        const char* home = std::getenv("HOME");
        if (home) p = fs::path(home) / typed.substr(typed.size() > 1 && typed[1] == '/' ? 2 : 1);
    }
    if (p.is_relative()) p = fs::path(folder) / p;
    std::string out = p.lexically_normal().string();
    // A trailing '/' names a folder: kept, so that a save there is refused as a folder.
    if (typed.back() != '/' && out.size() > 1 && out.back() == '/') out.pop_back();
    return out;
}

void open_file_browser(FileBrowserState& state, FileRequest request, const std::string& folder) {
    state.request = std::move(request);
    std::error_code ec;
    std::string start = fs::absolute(folder.empty() ? "." : folder, ec).string();
    if (ec || !is_folder(start)) start = fs::current_path(ec).string();
    state.path = state.request.name;
    state.listed.clear();
    enter_folder(state, start);
    state.open_requested = true;
}

void file_browser(FileBrowserState& s, CommandQueue& commands, LayoutProbe* probe) {
    if (s.open_requested) {
        ImGui::OpenPopup(kPopup);
        s.open_requested = false;
    }
    const ImGuiViewport* vp = ImGui::GetMainViewport();
    ImGui::SetNextWindowSize(ImVec2(std::min(640.0f, vp->WorkSize.x - 40), 0), ImGuiCond_Always);
    ImGui::SetNextWindowPos(vp->GetCenter(), ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
    if (!ImGui::BeginPopupModal(kPopup, nullptr,
                                ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoResize))
        return;
    const bool save = s.request.mode == FileRequest::Mode::Save;
    ImGui::TextUnformatted(s.request.title.c_str());
    ImGui::Spacing();
    if (ImGui::Button("Up")) enter_folder(s, fs::path(s.folder).parent_path().string());
    probe_widget(probe, "dialog.up");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("the folder above");
    ImGui::SameLine();
    ImGui::AlignTextToFramePadding();
    ImGui::TextColored(theme_vec4(ThemeColor::TextDim), "%s", s.folder.c_str());
    bool chosen = false;
    listing(s, &chosen, probe);

    if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
    ImGui::SetNextItemWidth(-1);
    const bool enter = ImGui::InputText(
        "##path", &s.path,
        ImGuiInputTextFlags_EnterReturnsTrue | ImGuiInputTextFlags_CallbackCompletion, complete,
        &s);
    probe_widget(probe, "dialog.path");
    if (ImGui::IsItemEdited()) {
        s.problem.clear();
        s.replace_armed.clear();
    }
    if (!s.problem.empty())
        ImGui::TextColored(theme_vec4(ThemeColor::Error), "%s", s.problem.c_str());
    else
        ImGui::TextDisabled("%s%sTab completes the path",
                            s.request.filter_label.empty() ? "" : s.request.filter_label.c_str(),
                            s.request.filter_label.empty() ? "" : ".  ");
    ImGui::Spacing();
    const float w = 90;
    ImGui::SetCursorPosX(ImGui::GetWindowWidth() - 2 * w - ImGui::GetStyle().ItemSpacing.x -
                         ImGui::GetStyle().WindowPadding.x);
    const char* ok = save ? (s.replace_armed.empty() ? "Save" : "Replace") : "Open";
    const bool ok_pressed = ImGui::Button((std::string(ok) + "###ok").c_str(), ImVec2(w, 0));
    probe_widget(probe, "dialog.ok");
    ImGui::SameLine();
    bool cancel = ImGui::Button("Cancel", ImVec2(w, 0));
    probe_widget(probe, "dialog.cancel");
    cancel |= ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape));
    if (!chosen && (enter || ok_pressed)) chosen = confirm(s);
    if (chosen) {
        if (s.request.make) commands.push(s.request.make(s.path));
        ImGui::CloseCurrentPopup();
    } else if (cancel) {
        ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
}

}  // namespace fsot::ui
