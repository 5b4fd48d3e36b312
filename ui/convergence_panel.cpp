#include "ui/convergence_panel.h"

#include <imgui.h>

#include "ui/line_plot.h"
#include "ui/theme.h"

namespace fsot::ui {

void convergence_panel(ConvergencePanelState& state, const ConvergenceSeries& s) {
    const float spacing = ImGui::GetStyle().ItemSpacing.x;
    const ImVec2 avail = ImGui::GetContentRegionAvail();
    const float w = (avail.x - spacing) / 2;
    const float h = avail.y - ImGui::GetFrameHeightWithSpacing();
    const ImU32 color = theme_u32(ThemeColor::Accent);
    PlotAxes by_iteration;
    by_iteration.x_label = "iteration";
    by_iteration.y_label = "error (RMS step)";
    by_iteration.log_y = true;
    by_iteration.log_x = state.log_x;
    line_plot("##by_iteration", {{&s.iteration, &s.error, color, "error"}}, by_iteration, ImVec2(w, h));
    ImGui::SameLine();
    PlotAxes by_time = by_iteration;
    by_time.x_label = "seconds";
    line_plot("##by_time", {{&s.seconds, &s.error, color, "error"}}, by_time, ImVec2(w, h));
    ImGui::Checkbox("Log x", &state.log_x);
    ImGui::SameLine();
    ImGui::TextDisabled("error = root-mean-square displacement of the points in one iteration");
}

}  // namespace fsot::ui
