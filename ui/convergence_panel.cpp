#include "ui/convergence_panel.h"

#include <imgui.h>

#include "ui/line_plot.h"
#include "ui/theme.h"
#include "ui/widgets.h"

namespace fsot::ui {

void convergence_panel(ConvergencePanelState& state, const ConvergenceSeries& s,
                       bool loss_available, LayoutProbe* probe) {
    const bool loss = loss_available && state.measure == 0;
    const std::vector<float>& it = loss ? s.loss_iteration : s.iteration;
    const std::vector<float>& sec = loss ? s.loss_seconds : s.seconds;
    const std::vector<float>& value = loss ? s.loss : s.step;
    const char* name = loss ? "sliced loss" : "RMS step";

    const float spacing = ImGui::GetStyle().ItemSpacing.x;
    const ImVec2 avail = ImGui::GetContentRegionAvail();
    const float w = (avail.x - spacing) / 2;
    const float h = avail.y - ImGui::GetFrameHeightWithSpacing();
    const ImU32 color = theme_u32(loss ? ThemeColor::Reference : ThemeColor::Accent);
    PlotAxes by_iteration;
    by_iteration.x_label = "iteration";
    by_iteration.y_label = name;
    by_iteration.log_y = true;
    by_iteration.log_x = state.log_x;
    by_iteration.integer_x = true;
    line_plot("##by_iteration", {{&it, &value, color, name}}, by_iteration, ImVec2(w, h));
    ImGui::SameLine();
    PlotAxes by_time = by_iteration;
    by_time.x_label = "seconds";
    by_time.integer_x = false;
    line_plot("##by_time", {{&sec, &value, color, name}}, by_time, ImVec2(w, h));

    ImGui::SetNextItemWidth(ImGui::GetFontSize() * 8);
    ImGui::BeginDisabled(!loss_available);
    int shown = loss ? 0 : 1;
    if (combo("##measure", &shown, {"Sliced loss", "RMS step"}, probe, "convergence.measure"))
        state.measure = shown;
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::Checkbox("Log x", &state.log_x);
    probe_widget(probe, "convergence.log_x");
    ImGui::SameLine();
    ImGui::TextDisabled(loss ? "the loss the optimizer minimises (paper eq. 7)"
                             : "RMS displacement per iteration");
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip(
            loss ? "sum over classes t of kappa_t / sum kappa times the integral over z of (m_z / "
                   "n) SW2^2,\n"
                   "measured on 64 directions a few times a second, off the UI thread"
                 : "root-mean-square displacement of the points in the last iteration");
}

}  // namespace fsot::ui
