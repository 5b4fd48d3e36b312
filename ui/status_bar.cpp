#include "ui/status_bar.h"

#include <imgui.h>

#include <algorithm>
#include <cinttypes>
#include <cstdio>
#include <string>

#include "ui/run_panel.h"
#include "ui/theme.h"

namespace fsot::ui {
namespace {

ImVec4 level_color(Notice::Level level) {
    switch (level) {
    case Notice::Level::Error: return theme_vec4(ThemeColor::Error);
    case Notice::Level::Warning: return theme_vec4(ThemeColor::Warning);
    default: return theme_vec4(ThemeColor::TextDim);
    }
}

}  // namespace

void status_bar(StatusBarState& state, const NoticeLog& notices, const RunStatus& run, double now,
                LayoutProbe* probe) {
    char loss[32] = "loss n/a";
    if (run.has_loss && !run.loss_unavailable)
        std::snprintf(loss, sizeof loss, "loss %.3e", run.loss);
    char iterations[48];
    if (run.target_iterations > 0)
        std::snprintf(iterations, sizeof iterations, "it %" PRIu64 " / %" PRIu64, run.iteration,
                      run.target_iterations);
    else
        std::snprintf(iterations, sizeof iterations, "it %" PRIu64, run.iteration);
    std::string left =
        run.seconds_left >= 0 ? "   " + format_duration(run.seconds_left) + " left" : "";
    const char* converged = !run.convergence_known ? ""
                            : run.converged        ? "   converged"
                                                   : "   converging";
    char right[256];
    std::snprintf(right, sizeof right, "%s   %s   %.0f it/s%s   %s%s   %.0f fps (%.1f ms)",
                  run.running ? "running" : "paused", iterations,
                  run.running ? run.iterations_per_second : 0.0, left.c_str(), loss, converged,
                  run.frames_per_second, run.frame_ms);
    const float right_w = ImGui::CalcTextSize(right).x;
    const float avail = ImGui::GetContentRegionAvail().x;
    if (const Notice* n = notices.on_status_bar(now)) {
        ImGui::PushClipRect(ImGui::GetCursorScreenPos(),
                            ImVec2(ImGui::GetCursorScreenPos().x + avail - right_w - 24,
                                   ImGui::GetCursorScreenPos().y + 100),
                            true);
        ImGui::TextColored(level_color(n->level), "%s", n->text.c_str());
        ImGui::PopClipRect();
        if (ImGui::IsItemClicked()) state.show_log = true;
        probe_widget(probe, "status.notice");
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s\n\n(click for the log)", n->text.c_str());
    } else {
        ImGui::TextDisabled("Ready. Drop a scene (.json) or an image on the window.");
    }
    ImGui::SameLine(std::max(0.0f, avail - right_w + ImGui::GetStyle().WindowPadding.x));
    ImGui::TextColored(
        run.running ? theme_vec4(ThemeColor::Success) : theme_vec4(ThemeColor::TextDim), "%s",
        right);
    // Text that does nothing when clicked: where a test clicks to close a menu or popup.
    if (probe) probe->record("status.summary", ImGui::GetItemRectMin(), ImGui::GetItemRectMax());
}

void notice_window(StatusBarState& state, const NoticeLog& notices, LayoutProbe* probe) {
    if (!state.show_log) return;
    ImGui::SetNextWindowSize(ImVec2(640, 320), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowPos(ImGui::GetMainViewport()->GetCenter(), ImGuiCond_FirstUseEver,
                            ImVec2(0.5f, 0.5f));
    if (ImGui::Begin("Log", &state.show_log, ImGuiWindowFlags_NoSavedSettings)) {
        if (probe)
            probe->record("window.log", ImGui::GetWindowPos(),
                          ImVec2(ImGui::GetWindowPos().x + ImGui::GetWindowSize().x,
                                 ImGui::GetWindowPos().y + ImGui::GetWindowSize().y));
        if (ImGui::SmallButton("Close")) state.show_log = false;
        probe_widget(probe, "window.log.close");
        for (const Notice& n : notices.all()) {
            ImGui::TextColored(theme_vec4(ThemeColor::TextDim), "%7.1f s", n.time);
            ImGui::SameLine();
            ImGui::PushTextWrapPos(0);
            ImGui::TextColored(n.level == Notice::Level::Info
                                   ? ImGui::GetStyleColorVec4(ImGuiCol_Text)
                                   : level_color(n.level),
                               "%s", n.text.c_str());
            ImGui::PopTextWrapPos();
        }
        if (ImGui::GetScrollY() >= ImGui::GetScrollMaxY()) ImGui::SetScrollHereY(1.0f);
    }
    ImGui::End();
}

}  // namespace fsot::ui
