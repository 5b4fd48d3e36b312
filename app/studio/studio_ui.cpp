#include "app/studio/studio_ui.h"

#include <imgui.h>

#include "app/studio/convergence_rule.h"
#include "core/presets.h"
#include "ui/panel_layout.h"
#include "ui/theme.h"

namespace fsot::studio {
namespace {

ui::RunStatus run_status(const StudioContext& c) {
    ui::RunStatus s;
    OptimizerWorkerStatus w = c.optimizer.status();
    s.running = w.running;
    s.has_optimizer = w.has_optimizer;
    s.backend = w.description;
    s.drawn_from_device = c.points_view.drawn_from_device();
    s.iterations_per_second = w.iterations_per_second;
    s.budget_ms = c.optimizer.budget_ms();
    if (c.snapshot) {
        s.iteration = c.snapshot->iteration;
        s.displacement = c.snapshot->displacement;
        s.optimize_seconds = c.snapshot->optimize_seconds;
        s.points = c.snapshot->count;
    }
    s.has_loss = c.has_loss;
    s.loss_unavailable = c.document.scene().points.coordinate == ClassCoordinate::Pixel;
    s.target_iterations = std::uint64_t(std::max(0, c.document.scene().optimizer.iterations));
    s.stop_at_target = c.ui.run.stop_at_target;
    if (s.running && s.iterations_per_second > 0 && s.iteration < s.target_iterations &&
        s.stop_at_target)
        s.seconds_left = double(s.target_iterations - s.iteration) / s.iterations_per_second;
    // The error shown in the convergence plots: the loss, or the RMS step without one.
    const ui::ConvergenceSeries& series = c.convergence.series();
    const bool by_loss = !s.loss_unavailable;
    const ConvergenceCheck check = by_loss ? check_convergence(series.loss_iteration, series.loss)
                                           : check_convergence(series.iteration, series.step);
    s.error_name = by_loss ? "sliced loss" : "RMS step";
    s.convergence_known = check.known;
    s.converged = check.converged;
    s.improvement = check.improvement;
    s.convergence_window = check.window;
    s.loss = c.last_loss.loss;
    s.frames_per_second = c.frames.frames_per_second();
    s.frame_ms = c.frames.average_work_ms();
    return s;
}

ui::MenuBarInfo menu_info(const StudioContext& c) {
    ui::MenuBarInfo m;
    m.presets = list_presets();
    m.examples = c.examples;
    m.recent = c.settings.recent;
    m.scene_path = c.document.path();
    m.scene_name = c.document.scene().name;
    m.ui_scale = c.ui.menu.ui_scale;
    m.modified = c.document.modified();
    m.can_undo = c.document.can_undo();
    m.can_redo = c.document.can_redo();
    m.undo_label = c.document.undo_label();
    m.redo_label = c.document.redo_label();
    const Scene& scene = c.document.scene();
    m.selected_class = ui::shown_class(c.ui.classes, scene);
    m.selected_class_name = scene.classes[m.selected_class].name;
    return m;
}

// While the desktop's file dialog is open beside the studio: a modal saying so, whose
// Cancel closes that dialog.
void native_dialog_notice(StudioContext& c, ui::LayoutProbe* probe) {
    const char* popup = "##native_dialog";
    if (c.file_dialogs.waiting() && !ImGui::IsPopupOpen(popup)) ImGui::OpenPopup(popup);
    ImGui::SetNextWindowPos(ImGui::GetMainViewport()->GetCenter(), ImGuiCond_Appearing,
                            ImVec2(0.5f, 0.5f));
    if (!ImGui::BeginPopupModal(popup, nullptr,
                                ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_AlwaysAutoResize))
        return;
    ImGui::Text("Choose the file in the %s dialog.", to_string(c.file_dialogs.tool()));
    if (ImGui::Button("Cancel")) c.file_dialogs.cancel();
    ui::probe_widget(probe, "dialog.cancel");
    if (!c.file_dialogs.waiting()) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
}

void record_panel(ui::LayoutProbe* probe, const char* name) {
    if (probe)
        probe->record(std::string("panel.") + name, ImGui::GetWindowPos(),
                      ImVec2(ImGui::GetWindowPos().x + ImGui::GetWindowSize().x,
                             ImGui::GetWindowPos().y + ImGui::GetWindowSize().y));
}

}  // namespace

void draw_ui(StudioContext& c) {
    ui::LayoutProbe* probe = c.options.test_layout.empty() ? nullptr : &c.probe;
    if (probe) probe->clear();
    const Scene& scene = c.document.scene();
    const ui::RunStatus status = run_status(c);
    UiState& u = c.ui;

    ui::menu_bar(u.menu, menu_info(c), u.points, u.status, u.layout, c.commands, u.files, probe);
    const ImGuiViewport* vp = ImGui::GetMainViewport();
    const ui::PanelLayout layout =
        ui::default_layout(vp->WorkPos, vp->WorkSize, u.optimizer_height, u.layout);

    if (ui::begin_panel("Optimizer", layout.optimizer)) {
        record_panel(probe, "optimizer");
        ui::run_panel(u.run, status, scene, c.commands, probe);
        u.optimizer_height = ImGui::GetCursorPosY() + ImGui::GetStyle().WindowPadding.y -
                             ImGui::GetStyle().ItemSpacing.y;
    }
    ImGui::End();
    if (ui::begin_panel("Classes", layout.classes)) {
        record_panel(probe, "classes");
        if (c.stipple.is_stippling())
            ui::stipple_panel(u.stipple, c.stipple.panel_info(), c.commands, probe);
        ui::class_panel(u.classes, scene, c.commands, u.files, probe);
    }
    ImGui::End();

    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(8, 6));
    if (ui::begin_panel("Points", layout.points,
                        ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse)) {
        record_panel(probe, "points");
        ui::PointsViewInfo info;
        info.draw = &PointsView::draw_callback;
        info.draw_data = &c.points_view;
        info.shown = c.points_view.shown();
        info.total = c.points_view.total();
        info.has_underlay = c.underlay.available();
        info.has_paper = c.stipple.active();
        ui::points_panel(u.points, scene, info, probe);
    }
    ImGui::End();
    ImGui::PopStyleVar();

    if (ui::begin_panel("Convergence", layout.convergence, ImGuiWindowFlags_NoScrollbar)) {
        record_panel(probe, "convergence");
        ui::convergence_panel(u.convergence, c.convergence.series(), !status.loss_unavailable,
                              probe);
    }
    ImGui::End();
    if (ui::begin_panel("Spectra", layout.spectra)) {
        record_panel(probe, "spectra");
        ui::spectra_panel(
            u.spectra, scene, [&](int id) { return c.spectrum_views.view(id); }, u.files, probe);
    }
    ImGui::End();

    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(10, 5));
    if (ui::begin_panel("##status", layout.status,
                        ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoScrollbar))
        ui::status_bar(u.status, c.notices, status, c.now(), probe);
    ImGui::End();
    ImGui::PopStyleVar();

    ui::layout_splitters(layout, u.layout, probe);
    ui::notice_window(u.status, c.notices, probe);
    ui::keys_window(u.menu, probe);
    ui::file_browser(u.browser, c.commands, probe);
    ui::unsaved_prompt(u.unsaved, c.commands, probe);
    native_dialog_notice(c, probe);
}

}  // namespace fsot::studio
