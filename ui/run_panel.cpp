#include "ui/run_panel.h"

#include <cinttypes>
#include <cstdio>

#include "ui/widgets.h"

namespace fsot::ui {
namespace {

void transport_row(const RunStatus& status, CommandQueue& commands) {
    const float spacing = ImGui::GetStyle().ItemSpacing.x;
    const float w = (ImGui::GetContentRegionAvail().x - 3 * spacing) / 4;
    if (status.running) {
        if (ImGui::Button("Pause", ImVec2(w, 0))) commands.push(Transport{TransportAction::Pause});
    } else if (accent_button("Play", ImVec2(w, 0))) {
        commands.push(Transport{TransportAction::Play});
    }
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Space");
    ImGui::SameLine();
    if (ImGui::Button("Step", ImVec2(w, 0))) commands.push(Transport{TransportAction::Step});
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("one iteration (S)");
    ImGui::SameLine();
    if (ImGui::Button("Reset", ImVec2(w, 0))) commands.push(Transport{TransportAction::Reset});
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("back to white noise from the scene's seed (R)");
    ImGui::SameLine();
    if (ImGui::Button("Reseed", ImVec2(w, 0))) commands.push(Transport{TransportAction::Reseed});
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("a new seed, then reset");
}

void stats_table(const RunStatus& s) {
    if (!ImGui::BeginTable("##stats", 2, ImGuiTableFlags_SizingStretchProp)) return;
    auto row = [](const char* name, const char* fmt, auto... args) {
        ImGui::TableNextRow();
        ImGui::TableSetColumnIndex(0);
        ImGui::TextColored(theme_vec4(ThemeColor::TextDim), "%s", name);
        ImGui::TableSetColumnIndex(1);
        ImGui::Text(fmt, args...);
    };
    row("Iteration", "%" PRIu64, s.iteration);
    row("Iterations / s", "%.0f", s.running ? s.iterations_per_second : 0.0);
    if (s.loss_unavailable)
        row("Error (sliced loss)", "%s", "n/a for pixel classes");
    else if (s.has_loss)
        row("Error (sliced loss)", "%.4e", s.loss);
    else
        row("Error (sliced loss)", "%s", "measuring...");
    row("RMS step", "%.3e", s.displacement);
    row("Points", "%zu", s.points);
    row("Optimizing for", "%.1f s", s.optimize_seconds);
    ImGui::TableNextRow();
    ImGui::TableSetColumnIndex(0);
    ImGui::TextColored(theme_vec4(ThemeColor::TextDim), "Backend");
    ImGui::TableSetColumnIndex(1);
    if (s.has_optimizer)
        ImGui::TextUnformatted(s.backend.c_str());
    else
        ImGui::TextColored(theme_vec4(ThemeColor::Warning), "none (see the status bar)");
    row("Drawn from", "%s", s.drawn_from_device ? "GPU buffer (CUDA-GL interop)" : "host copy");
    ImGui::EndTable();
}

void settings(RunPanelState& state, const Scene& scene, CommandQueue& commands) {
    const float label_w = ImGui::GetFontSize() * 8.5f;
    Scene edited = scene;
    OptimizerSettings& o = edited.optimizer;
    bool changed = false;
    std::string gesture;
    auto track = [&](const char* key) {
        if (ImGui::IsItemActivated()) ++state.gesture;
        gesture = std::string(key) + "." + std::to_string(state.gesture);
    };

    row_label("Directions K", label_w);
    int k = o.projections;
    if (ImGui::SliderInt("##K", &k, 1, 1024, "%d", ImGuiSliderFlags_Logarithmic)) {
        o.projections = k;
        changed = true;
    }
    track("projections");
    row_label("Step size", label_w);
    float eta = float(o.step_size);
    if (ImGui::SliderFloat("##eta", &eta, 0.05f, 8.0f, "%.2f", ImGuiSliderFlags_Logarithmic)) {
        o.step_size = eta;
        changed = true;
    }
    track("step_size");
    row_label("Update rule", label_w);
    int rule = static_cast<int>(o.rule);  // StepRule order: bounded, sgd, adam
    if (ImGui::Combo("##rule", &rule, "Bounded\0SGD\0Adam\0")) {
        o.rule = static_cast<StepRule>(rule);
        changed = true;
        gesture.clear();
    }
    row_label("Boundary", label_w);
    int boundary = edited.domain.boundary == Boundary::Bounded ? 0 : 1;
    if (ImGui::Combo("##boundary", &boundary, "Bounded (unit square)\0Toroidal (wraps)\0")) {
        edited.domain.boundary = boundary == 0 ? Boundary::Bounded : Boundary::Toroidal;
        changed = true;
        gesture.clear();
    }
    row_label("Backend", label_w);
    int backend = int(o.backend);
    if (ImGui::Combo("##backend", &backend, "Auto\0CPU\0CUDA\0")) {
        o.backend = BackendChoice(backend);
        changed = true;
        gesture.clear();
    }
    row_label("Seed", label_w);
    int seed = int(o.seed & 0x7fffffff);
    if (ImGui::InputInt("##seed", &seed, 1, 100, ImGuiInputTextFlags_EnterReturnsTrue) &&
        seed >= 0) {
        o.seed = std::uint64_t(seed);
        changed = true;
        gesture.clear();
    }
    if (changed) commands.push(EditScene{edited, "optimizer settings", gesture});
}

}  // namespace

void run_panel(RunPanelState& state, const RunStatus& status, const Scene& scene,
               CommandQueue& commands) {
    transport_row(status, commands);
    ImGui::Spacing();
    float budget = float(status.budget_ms);
    ImGui::SetNextItemWidth(-ImGui::GetFontSize() * 7.0f);
    if (ImGui::SliderFloat("Budget / frame", &budget, 1.0f, 60.0f, "%.0f ms"))
        commands.push(SetStepBudget{budget});
    help_marker(
        "Optimizer time granted per UI frame. The optimizer runs on its own thread, so the "
        "window stays responsive; a larger budget converges faster, a smaller one leaves "
        "more CPU for drawing.");
    ImGui::Spacing();
    stats_table(status);
    ImGui::Spacing();
    if (ImGui::CollapsingHeader("Optimizer settings")) settings(state, scene, commands);
}

}  // namespace fsot::ui
