#include "ui/error_tile_section.h"

#include <algorithm>
#include <cinttypes>
#include <cstdint>
#include <cstdio>
#include <vector>

#include "ui/line_plot.h"
#include "ui/spectrum_section_parts.h"
#include "ui/widgets.h"

namespace fsot::ui {
namespace {

// The test integrand.
void controls(SpectrumSection& section, const std::string& name, LayoutProbe* probe) {
    const float font = ImGui::GetFontSize();
    ImGui::AlignTextToFramePadding();
    ImGui::TextColored(theme_vec4(ThemeColor::TextDim), "Integrand");
    ImGui::SameLine();
    ImGui::SetNextItemWidth(font * 6.5f);
    int which = section.integrand == TestIntegrand::Edge ? 0 : 1;
    if (combo("##integrand", &which, {"Edge", "Gaussian"}, probe, name + ".integrand"))
        section.integrand = which == 0 ? TestIntegrand::Edge : TestIntegrand::Gaussian;
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip(
            "the integrand every pixel estimates: an edge (1 on one side of a line "
            "through the centre, 0 on the other: an object's or a shadow's boundary) "
            "or a smooth Gaussian bump");
}

// One error image, `side` square, with a caption above it; a grey box until there is one.
void error_picture(const TextureImage* image, float side, const char* caption,
                   const std::string& probe_name, LayoutProbe* probe) {
    ImDrawList* draw = ImGui::GetWindowDrawList();
    const float font = ImGui::GetFontSize();
    const ImVec2 origin = ImGui::GetCursorScreenPos();
    const ImVec2 a(origin.x, origin.y + font * 1.3f), b(a.x + side, a.y + side);
    ImGui::Dummy(ImVec2(side, font * 1.3f + side));
    draw->AddText(ImVec2(origin.x, origin.y + 2), theme_u32(ThemeColor::TextDim), caption);
    if (image && !image->empty()) {
        draw->AddImage(reinterpret_cast<ImTextureID>(static_cast<std::uintptr_t>(image->id())), a,
                       b);
    } else {
        draw->AddRectFilled(a, b, theme_u32(ThemeColor::Canvas), 4);
        const ImVec2 ts = ImGui::CalcTextSize("computing...");
        draw->AddText(ImVec2(a.x + (side - ts.x) / 2, a.y + (side - ts.y) / 2),
                      theme_u32(ThemeColor::TextDim), "computing...");
    }
    draw->AddRect(a, b, theme_u32(ThemeColor::Grid));
    if (probe) probe->record(probe_name, a, b);
}

// A row of two images on one scale, the tile's and white noise's, each with a caption.
void picture_row(const TextureImage* tile, const TextureImage* white, const char* what,
                 const char* tip, double limit, int spp, const std::string& name,
                 LayoutProbe* probe) {
    const float font = ImGui::GetFontSize();
    const float gap = font;
    const float side =
        std::max(font * 4, std::min((ImGui::GetContentRegionAvail().x - gap) / 2, font * 11));
    char caption[64], text[400];
    std::snprintf(text, sizeof text, tip, limit);
    std::snprintf(caption, sizeof caption, "%s, tile (%d spp)", what, spp);
    error_picture(tile, side, caption, name + "_tile", probe);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", text);
    ImGui::SameLine(0, gap);
    std::snprintf(caption, sizeof caption, "%s, white noise", what);
    error_picture(white, side, caption, name + "_white", probe);
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip(
            "%s\n\nwhite noise: the points the optimizer starts from (the "
            "scene's seed)",
            text);
}

// The error images (top) and the perceived error images (below), the tile's beside white
// noise's, and the perceived RMS of each.
void error_pictures(const SpectrumView& view, const std::string& name, LayoutProbe* probe) {
    picture_row(view.tile_error, view.white_error, "error",
                "the error of each pixel's estimate of the integrand from its samples: blue "
                "below the exact value, red above, white exact; both images on one scale, "
                "+-%.3g",
                view.error_limit, view.spp, name + ".error", probe);
    picture_row(view.tile_perceived, view.white_perceived, "perceived",
                "the perceived error: the error filtered by the scene's pixel kernel (the "
                "reconstruction and perceptual filter of paper eq. 9-11); blue below, red "
                "above; both images on one scale, +-%.3g",
                view.perceived_limit, view.spp, name + ".perceived", probe);
    ImGui::TextColored(theme_vec4(ThemeColor::TextDim), "perceived RMS");
    ImGui::SameLine();
    ImGui::Text("%.4f", view.tile_perceived_rms);
    ImGui::SameLine();
    ImGui::TextColored(theme_vec4(ThemeColor::TextDim), "white noise");
    ImGui::SameLine();
    ImGui::Text("%.4f", view.white_perceived_rms);
    if (view.white_perceived_rms > 0) {
        const double ratio = view.tile_perceived_rms / view.white_perceived_rms;
        ImGui::SameLine();
        ImGui::TextColored(theme_vec4(ratio < 1 ? ThemeColor::Success : ThemeColor::Warning),
                           "(%.3fx)", ratio);
    }
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip(
            "the RMS of this integrand's perceived error with the tile, with white "
            "noise, and their ratio: lower is better");
}

// The tile's error spectrum over random integrands and its radial average.
void error_spectrum(const SpectrumView& view, const std::string& name, bool log_power,
                    LayoutProbe* probe) {
    const float font = ImGui::GetFontSize();
    const float side = std::min(ImGui::GetContentRegionAvail().x * 0.33f, font * 10.0f);
    FrequencyAxis axis;
    axis.label = "k (cycles / pixel)";
    axis.step = 0.25;
    axis.label_step = 0.5;
    spectrum_image(view, side, name, probe, axis);
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip(
            "the tile's error spectrum: the periodogram of its error images over "
            "random Gaussian and Heaviside integrands, relative to a white-noise "
            "tile's (P = 1); a good tile is dark in the middle");
    ImGui::SameLine();
    // |k| in cycles per pixel, as the image beside it says.
    radial_plot(view, theme_color(ThemeColor::Accent), "|k|", "error power", log_power, side, name,
                probe);
}

}  // namespace

void error_tile_body(SpectrumSection& section, const Scene& scene, const SpectrumView& view,
                     const std::string& name, bool log_power, FileRequests& files,
                     LayoutProbe* probe) {
    controls(section, name, probe);
    error_pictures(view, name, probe);
    ImGui::Spacing();
    if (view.integrands > 0)
        ImGui::TextColored(theme_vec4(ThemeColor::TextDim),
                           "error spectrum over %d random integrands", view.integrands);
    else
        ImGui::TextColored(theme_vec4(ThemeColor::TextDim), "error spectrum");
    error_spectrum(view, name, log_power, probe);
    if (!view.error.empty()) {
        ImGui::PushTextWrapPos(0);
        ImGui::TextColored(theme_vec4(ThemeColor::Error), "%s", view.error.c_str());
        ImGui::PopTextWrapPos();
        return;
    }
    if (!view.radial) {
        ImGui::TextDisabled("waiting for the first result");
        return;
    }
    ImGui::TextColored(theme_vec4(ThemeColor::TextDim), "low-freq. power");
    ImGui::SameLine();
    ImGui::Text("%.3f", view.low_frequency_power);
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip(
            "the tile's error power below 1/8 cycle per pixel over a white-noise "
            "tile's (`fsot analyze`'s measure, here over %d random integrands); "
            "points of iteration %" PRIu64 ", computed in %.0f ms",
            view.integrands, view.iteration, view.compute_ms);
    ImGui::SameLine();
    ImGui::TextColored(theme_vec4(ThemeColor::TextDim), " perceived RMS");
    ImGui::SameLine();
    ImGui::Text("%.3f", view.perceived_rms_ratio);
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip(
            "the RMS of the perceived error over the random integrands, relative "
            "to a white-noise tile's (1: no better than white noise)");
    export_buttons(section.id, scene, section_title_of(scene, section),
                   section_slug_of(scene, section), name, files, probe);
}

}  // namespace fsot::ui
