#pragma once
#include <memory>
#include <optional>
#include <string>

#include "app/studio/convergence_log.h"
#include "app/studio/file_dialogs.h"
#include "app/studio/frame_stats.h"
#include "app/studio/loss_worker.h"
#include "app/studio/optimizer_worker.h"
#include "app/studio/points_view.h"
#include "app/studio/scene_document.h"
#include "app/studio/spectrum_views.h"
#include "app/studio/spectrum_worker.h"
#include "app/studio/stipple_state.h"
#include "app/studio/studio_options.h"
#include "app/studio/studio_settings.h"
#include "app/studio/target_underlay.h"
#include "ui/class_panel.h"
#include "ui/commands.h"
#include "ui/convergence_panel.h"
#include "ui/file_browser.h"
#include "ui/file_request.h"
#include "ui/layout_probe.h"
#include "ui/menu_bar.h"
#include "ui/notice_log.h"
#include "ui/points_panel.h"
#include "ui/run_panel.h"
#include "ui/spectra_panel.h"
#include "ui/status_bar.h"
#include "ui/stipple_panel.h"
#include "ui/unsaved_prompt.h"

namespace fsot::studio {

// Every panel's widget state, owned here and nowhere else (no function statics).
struct UiState {
    ui::RunPanelState run;
    ui::ClassPanelState classes;
    ui::StipplePanelState stipple;
    ui::PointsViewState points;
    ui::SpectraPanelState spectra;
    ui::ConvergencePanelState convergence;
    ui::StatusBarState status;
    ui::MenuBarState menu;
    ui::FileRequests files;  // a panel's ask for a file, answered by the app
    ui::FileBrowserState browser;
    ui::UnsavedPromptState unsaved;
    ui::LayoutSizes layout;      // seams the user dragged
    float optimizer_height = 0;  // measured each frame: the layout fits the optimizer panel to it
};

// All of the studio's state, in one owned object (polyscope's lesson about scattered
// statics). Needs a current GL context: create it after the window.
struct StudioContext {
    StudioContext(const StudioOptions& options, const Scene& scene, const std::string& scene_path);

    StudioOptions options;
    // Interactive runs only: what the studio remembers between runs, and where.
    bool remember = false;
    std::string settings_path;
    StudioSettings settings;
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
    StippleState stipple;  // the stippling the scene is, when it is one
    FileDialogs file_dialogs;
    std::vector<ui::ExampleScene> examples;  // assets/scenes, for the Presets menu

    std::shared_ptr<const PointSnapshot> snapshot;  // the latest the worker published
    // The latest with the points on the host: what spectra, the loss and exports read.
    std::shared_ptr<const PointSnapshot> host_snapshot;
    bool has_loss = false;
    LossSample last_loss;
    std::uint64_t sent_revision = 0;       // the scene revision the worker has
    std::size_t sections_class_count = 0;  // classes the spectrum sections were made for
    bool sections_error_tile = false;      // ... and whether for an error tile
    std::uint64_t seen_revision = 0;       // the scene revision the views last followed
    std::size_t seen_count = 0;            // ... and its point count and dimension
    int seen_dim = 0;
    std::string screenshot_request;  // taken after this frame is drawn
    // A command that would drop unsaved edits, held back while the user is asked.
    std::optional<ui::Command> pending;
    bool quit = false;

    double now() const;  // seconds since start, for notices
    void note(ui::Notice::Level level, const std::string& text);
    void error(const std::string& text) { note(ui::Notice::Level::Error, text); }
    // Writes the settings (interactive runs); a failure is reported, never fatal.
    void save_settings();
    // The folder a file dialog starts in for `place`.
    std::string start_folder(ui::FileRequest::Place place) const;

  private:
    double start_;
};

}  // namespace fsot::studio
