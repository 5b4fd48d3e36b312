#pragma once
#include <memory>
#include <string>

#include "app/studio/convergence_log.h"
#include "app/studio/frame_stats.h"
#include "app/studio/loss_worker.h"
#include "app/studio/optimizer_worker.h"
#include "app/studio/points_view.h"
#include "app/studio/scene_document.h"
#include "app/studio/spectrum_views.h"
#include "app/studio/spectrum_worker.h"
#include "app/studio/studio_options.h"
#include "app/studio/target_underlay.h"
#include "ui/class_panel.h"
#include "ui/commands.h"
#include "ui/convergence_panel.h"
#include "ui/layout_probe.h"
#include "ui/menu_bar.h"
#include "ui/notice_log.h"
#include "ui/path_prompt.h"
#include "ui/points_panel.h"
#include "ui/run_panel.h"
#include "ui/spectra_panel.h"
#include "ui/status_bar.h"

namespace fsot::studio {

// Every panel's widget state, owned here and nowhere else (no function statics).
struct UiState {
    ui::RunPanelState run;
    ui::ClassPanelState classes;
    ui::PointsViewState points;
    ui::SpectraPanelState spectra;
    ui::ConvergencePanelState convergence;
    ui::StatusBarState status;
    ui::MenuBarState menu;
    ui::PathPrompt prompt;
    float optimizer_height = 0;  // measured each frame: the layout fits the optimizer panel to it
};

// All of the studio's state, in one owned object (polyscope's lesson about scattered
// statics). Needs a current GL context: create it after the window.
struct StudioContext {
    StudioContext(const StudioOptions& options, const Scene& scene, const std::string& scene_path);

    StudioOptions options;
    SceneDocument document;
    OptimizerWorker optimizer;
    SpectrumWorker spectra;
    LossWorker loss;
    ConvergenceLog convergence;
    FrameStats frames;
    ui::NoticeLog notices;
    ui::CommandQueue commands;
    UiState ui;
    ui::LayoutProbe probe;  // filled only in --test-layout mode

    PointsView points_view;
    SpectrumViews spectrum_views;
    TargetUnderlay underlay;

    std::shared_ptr<const PointSnapshot> snapshot;  // the latest the worker published
    bool has_loss = false;
    LossSample last_loss;
    std::uint64_t sent_revision = 0;       // the scene revision the worker has
    std::size_t sections_class_count = 0;  // classes the spectrum sections were made for
    std::string screenshot_request;        // taken after this frame is drawn
    bool quit = false;

    double now() const;  // seconds since start, for notices
    void note(ui::Notice::Level level, const std::string& text);
    void error(const std::string& text) { note(ui::Notice::Level::Error, text); }

  private:
    double start_;
};

}  // namespace fsot::studio
