#include "ui/stipple_panel.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "ui/widgets.h"

namespace fsot::ui {
namespace {

const std::vector<std::string> kColourSpecs = {"mono", "cmyk", "rgb"};
const std::vector<std::string> kColourLabels = {"Mono (black ink)", "CMYK inks", "RGB lights"};

void push(CommandQueue& commands, const StippleSettings& s, const std::string& what,
          const std::string& gesture = "") {
    commands.push(Restipple{s, what, gesture});
}

// Mono, CMYK, RGB, or the scene's own channel list (a scene file may name any).
void colours_row(const StipplePanelInfo& info, CommandQueue& commands, float label_w,
                 LayoutProbe* probe) {
    const std::string spec = stipple_colours_spec(info.settings.colours);
    std::vector<std::string> labels = kColourLabels;
    int index =
        int(std::find(kColourSpecs.begin(), kColourSpecs.end(), spec) - kColourSpecs.begin());
    if (index == int(kColourSpecs.size())) labels.push_back("Channels " + spec);
    row_label("Colours", label_w);
    if (combo("##colours", &index, labels, probe, "stipple.colours") &&
        index < int(kColourSpecs.size())) {
        // As `fsot stipple --colors` with the other options kept: gamma goes back to the
        // default for the new channel count (auto for one, 1 for colour).
        StippleSettings s = default_stipple_settings(info.settings.image, kColourSpecs[index]);
        s.base_dir = info.settings.base_dir;
        s.points = info.settings.points;
        s.levels = info.settings.levels;
        push(commands, s, "stippling colours");
    }
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip(
            "mono: the image's darkness in black ink; CMYK: four inks and all their "
            "unions (15 classes); RGB: three lights on black");
}

// Auto (the luminance's 1st and 99th percentiles), none, or black and white points.
void levels_rows(StipplePanelState& state, const StipplePanelInfo& info, CommandQueue& commands,
                 float label_w, LayoutProbe* probe) {
    const Levels& levels = info.settings.levels;
    int mode = levels.mode == Levels::Mode::Auto ? 0 : levels.mode == Levels::Mode::None ? 1 : 2;
    row_label("Levels", label_w);
    if (combo("##levels", &mode,
              {"Auto (1st to 99th percentile)", "None", "Black and white points"}, probe,
              "stipple.levels")) {
        StippleSettings s = info.settings;
        if (mode == 0) s.levels = Levels::automatic();
        if (mode == 1) s.levels = Levels::none();
        if (mode == 2) {
            // start from what auto chose, so that switching changes nothing yet
            const ToneReport* t = info.tones.empty() ? nullptr : &info.tones[0];
            s.levels =
                t && t->white > t->black ? Levels::fixed(t->black, t->white) : Levels::fixed(0, 1);
        }
        push(commands, s, "stippling levels");
    }
    if (levels.mode != Levels::Mode::Fixed) return;
    // Each slider stops short of the other, so that black < white always holds.
    constexpr float kGap = 0.01f;
    float black = float(levels.black), white = float(levels.white);
    row_label("Black", label_w);
    const bool black_changed =
        ImGui::SliderFloat("##black", &black, 0.0f, std::max(0.0f, white - kGap), "%.3f");
    if (ImGui::IsItemActivated()) ++state.gesture;
    probe_widget(probe, "stipple.black");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("colour values at or below this are full ink");
    row_label("White", label_w);
    const bool white_changed =
        ImGui::SliderFloat("##white", &white, std::min(1.0f, black + kGap), 1.0f, "%.3f");
    if (ImGui::IsItemActivated()) ++state.gesture;
    probe_widget(probe, "stipple.white");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("colour values at or above this are paper");
    if ((black_changed || white_changed) && black < white) {
        StippleSettings s = info.settings;
        s.levels = Levels::fixed(black, white);
        push(commands, s, "stippling levels", "stipple.levels." + std::to_string(state.gesture));
    }
}

// A number for every channel; in mono, Auto chooses it for the dots (core/tone.h).
void gamma_row(StipplePanelState& state, const StipplePanelInfo& info, CommandQueue& commands,
               float label_w, LayoutProbe* probe) {
    const bool mono = info.settings.colours.channels.size() == 1;
    row_label("Gamma", label_w);
    ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x - button_width("Auto") -
                            ImGui::GetStyle().ItemSpacing.x);
    float gamma = float(info.settings.gamma);
    if (ImGui::SliderFloat("##gamma", &gamma, 0.25f, 8.0f, "%.2f", ImGuiSliderFlags_Logarithmic) &&
        gamma > 0) {
        StippleSettings s = info.settings;
        s.gamma = gamma;
        s.auto_gamma = false;
        push(commands, s, "stippling gamma", "stipple.gamma." + std::to_string(state.gesture));
    }
    if (ImGui::IsItemActivated()) ++state.gesture;
    probe_widget(probe, "stipple.gamma");
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("density = value ^ gamma: above 1 the darks gain");
    ImGui::SameLine();
    ImGui::BeginDisabled(!mono);
    if (ImGui::Button("Auto")) {
        StippleSettings s = info.settings;
        s.auto_gamma = true;
        push(commands, s, "stippling gamma");
    }
    ImGui::EndDisabled();
    probe_widget(probe, "stipple.auto_gamma");
    if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
        ImGui::SetTooltip(mono
                              ? "the smallest gamma at which the densest tenth of the image is 10x "
                                "as dense as the sparsest, as the dots can show it"
                              : "one gamma per ink would shift the hues: colour keeps a number");
}

}  // namespace

void stipple_panel(StipplePanelState& state, const StipplePanelInfo& info, CommandQueue& commands,
                   LayoutProbe* probe) {
    section_title("Stippling");
    const float label_w = ImGui::GetFontSize() * 5.5f;
    const std::string image = info.settings.image.substr(info.settings.image.find_last_of('/') + 1);
    ImGui::TextColored(theme_vec4(ThemeColor::TextDim), "%s, %zu dots", image.c_str(),
                       info.settings.points);
    colours_row(info, commands, label_w, probe);
    levels_rows(state, info, commands, label_w, probe);
    gamma_row(state, info, commands, label_w, probe);
    ImGui::PushTextWrapPos(0);
    if (!info.error.empty())
        ImGui::TextColored(theme_vec4(ThemeColor::Error), "%s", info.error.c_str());
    for (std::size_t k = 0; k < info.tones.size() && k < info.channel_names.size(); ++k) {
        const ToneReport& t = info.tones[k];
        char line[200];
        if (t.levels_skipped)
            std::snprintf(line, sizeof line, "%s: %.0f%% of the dots; levels none (too flat)",
                          info.channel_names[k].c_str(), 100 * info.ink_share[k]);
        else if (std::isinf(t.contrast))
            std::snprintf(line, sizeof line,
                          "%s: %.0f%% of the dots; levels %.3f to %.3f, gamma %.2f; "
                          "its sparsest tenth has no ink",
                          info.channel_names[k].c_str(), 100 * info.ink_share[k], t.black, t.white,
                          t.gamma);
        else
            std::snprintf(line, sizeof line,
                          "%s: %.0f%% of the dots; levels %.3f to %.3f, gamma %.2f; "
                          "densest tenth %.1fx the sparsest",
                          info.channel_names[k].c_str(), 100 * info.ink_share[k], t.black, t.white,
                          t.gamma, t.contrast);
        ImGui::TextColored(theme_vec4(ThemeColor::TextDim), "%s", line);
    }
    for (const std::string& n : info.notices)
        if (n.find("left out") != std::string::npos)
            ImGui::TextColored(theme_vec4(ThemeColor::TextDim), "%s", n.c_str());
    ImGui::PopTextWrapPos();
}

}  // namespace fsot::ui
