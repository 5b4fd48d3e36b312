#include "ui/run_panel.h"

#include <algorithm>
#include <cinttypes>
#include <cstdio>

#include "ui/widgets.h"

namespace fsot::ui {
namespace {

void transport_row(const RunStatus& status, CommandQueue& commands, LayoutProbe* probe) {
    const float spacing = ImGui::GetStyle().ItemSpacing.x;
    const float w = (ImGui::GetContentRegionAvail().x - 3 * spacing) / 4;
    // "###play": one widget whether it reads Play or Pause.
    if (status.running) {
        if (ImGui::Button("Pause###play", ImVec2(w, 0)))
            commands.push(Transport{TransportAction::Pause});
    } else if (accent_button("Play###play", ImVec2(w, 0))) {
        commands.push(Transport{TransportAction::Play});
    }
    probe_widget(probe, "optimizer.play_pause");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Space");
    ImGui::SameLine();
    if (ImGui::Button("Step", ImVec2(w, 0))) commands.push(Transport{TransportAction::Step});
    probe_widget(probe, "optimizer.step");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("one iteration (S)");
    ImGui::SameLine();
    if (ImGui::Button("Reset", ImVec2(w, 0))) commands.push(Transport{TransportAction::Reset});
    probe_widget(probe, "optimizer.reset");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("back to white noise from the scene's seed (R)");
    ImGui::SameLine();
    if (ImGui::Button("Reseed", ImVec2(w, 0))) commands.push(Transport{TransportAction::Reseed});
    probe_widget(probe, "optimizer.reseed");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("a new seed, then reset");
}

void progress_rows(RunPanelState& state, const RunStatus& s, LayoutProbe* probe) {
    const float label_w = ImGui::GetFontSize() * 8.5f;
    // Iteration i / N as a bar; past N (running on) the bar stays full.
    char text[64];
    if (s.target_iterations > 0)
        std::snprintf(text, sizeof text, "%" PRIu64 " / %" PRIu64, s.iteration,
                      s.target_iterations);
    else
        std::snprintf(text, sizeof text, "%" PRIu64, s.iteration);
    row_label("Iteration", label_w);
    const float fraction =
        s.target_iterations ? std::min(1.0f, float(s.iteration) / float(s.target_iterations)) : 0;
    ImGui::ProgressBar(fraction, ImVec2(-1, 0), text);
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("iterations run / the scene's iteration count (optimizer.iterations)");
    row_label("When done", label_w);
    int mode = state.stop_at_target ? 0 : 1;
    const std::string stop = "Pause at " + std::to_string(s.target_iterations);
    if (combo("##when_done", &mode, {stop, "Run on"}, probe, "optimizer.when_done"))
        state.stop_at_target = mode == 0;
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip(
            "pause when the run reaches the scene's iteration count, or run on "
            "past it (Play after a pause always runs on)");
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
    row("Iterations / s", "%.0f", s.running ? s.iterations_per_second : 0.0);
    if (s.seconds_left >= 0)
        row("Time left", "%s", format_duration(s.seconds_left).c_str());
    else
        row("Time left", "%s", s.running ? "-" : "paused");
    if (s.loss_unavailable)
        row("Error (sliced loss)", "%s", "n/a for pixel classes");
    else if (s.has_loss)
        row("Error (sliced loss)", "%.4e", s.loss);
    else
        row("Error (sliced loss)", "%s", "measuring...");
    ImGui::TableNextRow();
    ImGui::TableSetColumnIndex(0);
    ImGui::TextColored(theme_vec4(ThemeColor::TextDim), "Converged");
    ImGui::TableSetColumnIndex(1);
    const std::string conv = convergence_text(s);
    if (s.converged)
        ImGui::TextColored(theme_vec4(ThemeColor::Success), "%s", conv.c_str());
    else
        ImGui::TextUnformatted(conv.c_str());
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", convergence_rule_text());
    row("RMS step", "%.3e", s.displacement);
    row("Points", "%zu", s.points);
    row("Optimizing for", "%s", format_duration(s.optimize_seconds).c_str());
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

void settings(RunPanelState& state, const Scene& scene, CommandQueue& commands,
              LayoutProbe* probe) {
    const float label_w = ImGui::GetFontSize() * 8.5f;
    Scene edited = scene;
    OptimizerSettings& o = edited.optimizer;
    bool changed = false;
    std::string gesture;
    auto track = [&](const char* key) {
        if (ImGui::IsItemActivated()) ++state.gesture;
        gesture = std::string(key) + "." + std::to_string(state.gesture);
    };
    auto choose = [&](const char* id, int* index, const std::vector<std::string>& items,
                      const char* name) {
        if (!combo(id, index, items, probe, std::string("optimizer.") + name)) return false;
        changed = true;
        gesture.clear();
        return true;
    };

    row_label("Directions K", label_w);
    int k = o.projections;
    if (ImGui::SliderInt("##K", &k, 1, 1024, "%d", ImGuiSliderFlags_Logarithmic)) {
        o.projections = k;
        changed = true;
    }
    track("projections");
    probe_widget(probe, "optimizer.directions");
    row_label("Step size", label_w);
    float eta = float(o.step_size);
    if (ImGui::SliderFloat("##eta", &eta, 0.05f, 8.0f, "%.2f", ImGuiSliderFlags_Logarithmic)) {
        o.step_size = eta;
        changed = true;
    }
    track("step_size");
    probe_widget(probe, "optimizer.step_size");
    row_label("Update rule", label_w);
    int rule = static_cast<int>(o.rule);  // StepRule order: bounded, sgd, adam
    if (choose("##rule", &rule, {"Bounded", "SGD", "Adam"}, "rule"))
        o.rule = static_cast<StepRule>(rule);
    row_label("Boundary", label_w);
    int boundary = edited.domain.boundary == Boundary::Bounded ? 0 : 1;
    if (choose("##boundary", &boundary, {"Bounded (unit square)", "Toroidal (wraps)"}, "boundary"))
        edited.domain.boundary = boundary == 0 ? Boundary::Bounded : Boundary::Toroidal;
    row_label("Backend", label_w);
    int backend = int(o.backend);
    if (choose("##backend", &backend, {"Auto", "CPU", "CUDA"}, "backend"))
        o.backend = BackendChoice(backend);
    row_label("Seed", label_w);
    int seed = int(o.seed & 0x7fffffff);
    if (ImGui::InputInt("##seed", &seed, 1, 100, ImGuiInputTextFlags_EnterReturnsTrue) &&
        seed >= 0) {
        o.seed = std::uint64_t(seed);
        changed = true;
        gesture.clear();
    }
    probe_widget(probe, "optimizer.seed");
    if (changed) commands.push(EditScene{edited, "optimizer settings", gesture});
}

}  // namespace

std::string format_duration(double seconds) {
    char buf[48];
    if (!(seconds >= 0)) return "-";
    if (seconds < 60)
        std::snprintf(buf, sizeof buf, "%.0f s", seconds);
    else if (seconds < 3600)
        std::snprintf(buf, sizeof buf, "%d min %02d s", int(seconds / 60), int(seconds) % 60);
    else
        std::snprintf(buf, sizeof buf, "%d h %02d min", int(seconds / 3600),
                      int(seconds / 60) % 60);
    return buf;
}

const char* convergence_rule_text() {
    return "Converged: over the last quarter of the iterations run (at least the last 200), "
           "the best error improved by less than 1%.";
}

std::string convergence_text(const RunStatus& s) {
    if (!s.convergence_known) return "not yet judged";
    char buf[96];
    std::snprintf(buf, sizeof buf, "%s (%s %+.1f%% in %" PRIu64 " it)", s.converged ? "yes" : "no",
                  s.error_name, -100 * s.improvement, s.convergence_window);
    return buf;
}

void run_panel(RunPanelState& state, const RunStatus& status, const Scene& scene,
               CommandQueue& commands, LayoutProbe* probe) {
    transport_row(status, commands, probe);
    ImGui::Spacing();
    float budget = float(status.budget_ms);
    ImGui::SetNextItemWidth(-ImGui::GetFontSize() * 7.0f);
    if (ImGui::SliderFloat("Budget / frame", &budget, 1.0f, 60.0f, "%.0f ms"))
        commands.push(SetStepBudget{budget});
    probe_widget(probe, "optimizer.budget");
    help_marker(
        "Optimizer time granted per UI frame. The optimizer runs on its own thread, so the "
        "window stays responsive; a larger budget converges faster, a smaller one leaves "
        "more CPU for drawing.");
    ImGui::Spacing();
    progress_rows(state, status, probe);
    stats_table(status);
    ImGui::Spacing();
    const bool open = ImGui::CollapsingHeader("Optimizer settings");
    probe_widget(probe, "optimizer.settings");
    if (open) settings(state, scene, commands, probe);
}

}  // namespace fsot::ui
