#include "ui/theme.h"

#include <cstdio>

namespace fsot::ui {
namespace {

constexpr float kFontSize = 15.0f;
const char* const kFontPaths[] = {
    "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
    "/usr/share/fonts/TTF/DejaVuSans.ttf",
};

bool file_exists(const char* path) {
    if (std::FILE* f = std::fopen(path, "rb")) {
        std::fclose(f);
        return true;
    }
    return false;
}

ImVec4 rgb(float r, float g, float b, float a = 1.0f) { return ImVec4(r, g, b, a); }

void set_colors(ImGuiStyle& style) {
    ImVec4* c = style.Colors;
    const ImVec4 bg = rgb(0.105f, 0.110f, 0.125f), panel = rgb(0.130f, 0.136f, 0.155f);
    const ImVec4 frame = rgb(0.185f, 0.195f, 0.220f), frame_hover = rgb(0.235f, 0.248f, 0.280f);
    const ImVec4 accent = theme_vec4(ThemeColor::Accent);
    const ImVec4 accent_soft = rgb(accent.x, accent.y, accent.z, 0.55f);
    c[ImGuiCol_Text] = rgb(0.90f, 0.91f, 0.93f);
    c[ImGuiCol_TextDisabled] = rgb(0.50f, 0.52f, 0.56f);
    c[ImGuiCol_WindowBg] = panel;
    c[ImGuiCol_ChildBg] = rgb(0, 0, 0, 0);
    c[ImGuiCol_PopupBg] = rgb(0.120f, 0.125f, 0.142f, 0.98f);
    c[ImGuiCol_Border] = rgb(0.26f, 0.27f, 0.30f, 0.70f);
    c[ImGuiCol_BorderShadow] = rgb(0, 0, 0, 0);
    c[ImGuiCol_FrameBg] = frame;
    c[ImGuiCol_FrameBgHovered] = frame_hover;
    c[ImGuiCol_FrameBgActive] = rgb(0.27f, 0.29f, 0.33f);
    c[ImGuiCol_TitleBg] = bg;
    c[ImGuiCol_TitleBgActive] = bg;
    c[ImGuiCol_TitleBgCollapsed] = bg;
    c[ImGuiCol_MenuBarBg] = bg;
    c[ImGuiCol_ScrollbarBg] = rgb(0, 0, 0, 0);
    c[ImGuiCol_ScrollbarGrab] = rgb(0.28f, 0.29f, 0.33f);
    c[ImGuiCol_ScrollbarGrabHovered] = rgb(0.34f, 0.36f, 0.40f);
    c[ImGuiCol_ScrollbarGrabActive] = rgb(0.40f, 0.42f, 0.47f);
    c[ImGuiCol_CheckMark] = accent;
    // The value is drawn over the grab: a faint grab keeps it readable.
    c[ImGuiCol_SliderGrab] = rgb(accent.x, accent.y, accent.z, 0.30f);
    c[ImGuiCol_SliderGrabActive] = rgb(accent.x, accent.y, accent.z, 0.55f);
    c[ImGuiCol_Button] = frame;
    c[ImGuiCol_ButtonHovered] = frame_hover;
    c[ImGuiCol_ButtonActive] = accent_soft;
    c[ImGuiCol_Header] = rgb(0.20f, 0.215f, 0.245f);
    c[ImGuiCol_HeaderHovered] = rgb(0.245f, 0.26f, 0.295f);
    c[ImGuiCol_HeaderActive] = rgb(0.28f, 0.30f, 0.34f);
    c[ImGuiCol_Separator] = rgb(0.24f, 0.25f, 0.28f);
    c[ImGuiCol_SeparatorHovered] = accent_soft;
    c[ImGuiCol_SeparatorActive] = accent;
    c[ImGuiCol_ResizeGrip] = rgb(0, 0, 0, 0);
    c[ImGuiCol_ResizeGripHovered] = accent_soft;
    c[ImGuiCol_ResizeGripActive] = accent;
    c[ImGuiCol_Tab] = frame;
    c[ImGuiCol_TabHovered] = frame_hover;
    c[ImGuiCol_TabActive] = rgb(0.25f, 0.27f, 0.31f);
    c[ImGuiCol_PlotLines] = accent;
    c[ImGuiCol_PlotLinesHovered] = rgb(1.0f, 0.75f, 0.35f);
    c[ImGuiCol_PlotHistogram] = accent;
    c[ImGuiCol_TableHeaderBg] = bg;
    c[ImGuiCol_TableBorderStrong] = rgb(0.26f, 0.27f, 0.30f);
    c[ImGuiCol_TableBorderLight] = rgb(0.21f, 0.22f, 0.25f);
    c[ImGuiCol_TableRowBg] = rgb(0, 0, 0, 0);
    c[ImGuiCol_TableRowBgAlt] = rgb(1, 1, 1, 0.025f);
    c[ImGuiCol_TextSelectedBg] = rgb(accent.x, accent.y, accent.z, 0.35f);
    c[ImGuiCol_NavHighlight] = accent;
    c[ImGuiCol_ModalWindowDimBg] = rgb(0, 0, 0, 0.5f);
}

}  // namespace

Rgb theme_color(ThemeColor color) {
    switch (color) {
    case ThemeColor::Canvas: return {0.062f, 0.066f, 0.076f};
    case ThemeColor::Domain: return {0.098f, 0.104f, 0.120f};
    case ThemeColor::Underlay: return {0.78f, 0.74f, 0.66f};
    case ThemeColor::Accent: return {0.33f, 0.62f, 0.96f};
    case ThemeColor::TextDim: return {0.60f, 0.62f, 0.66f};
    case ThemeColor::Grid: return {0.30f, 0.31f, 0.35f};
    case ThemeColor::Reference: return {0.95f, 0.72f, 0.30f};
    case ThemeColor::Error: return {1.00f, 0.42f, 0.40f};
    case ThemeColor::Warning: return {0.98f, 0.78f, 0.35f};
    case ThemeColor::Success: return {0.45f, 0.84f, 0.52f};
    }
    return {1, 1, 1};
}

ImVec4 theme_vec4(ThemeColor color, float alpha) {
    Rgb c = theme_color(color);
    return ImVec4(c.r, c.g, c.b, alpha);
}

ImU32 theme_u32(ThemeColor color, float alpha) {
    return ImGui::ColorConvertFloat4ToU32(theme_vec4(color, alpha));
}

void apply_theme(float scale) {
    ImGuiStyle& style = ImGui::GetStyle();
    style = ImGuiStyle();
    style.WindowPadding = ImVec2(12, 10);
    style.FramePadding = ImVec2(8, 4);
    style.ItemSpacing = ImVec2(8, 6);
    style.ItemInnerSpacing = ImVec2(6, 4);
    style.CellPadding = ImVec2(6, 3);
    style.IndentSpacing = 16;
    style.ScrollbarSize = 12;
    style.GrabMinSize = 6;
    style.WindowBorderSize = 1;
    style.ChildBorderSize = 1;
    style.PopupBorderSize = 1;
    style.FrameBorderSize = 0;
    style.WindowRounding = 0;  // tiled panels meet edge to edge
    style.ChildRounding = 4;
    style.FrameRounding = 4;
    style.PopupRounding = 4;
    style.ScrollbarRounding = 6;
    style.GrabRounding = 3;
    style.TabRounding = 4;
    style.WindowTitleAlign = ImVec2(0.0f, 0.5f);
    style.WindowMenuButtonPosition = ImGuiDir_None;
    set_colors(style);
    style.ScaleAllSizes(scale);

    ImGuiIO& io = ImGui::GetIO();
    io.Fonts->Clear();
    bool loaded = false;
    for (const char* path : kFontPaths)
        if (file_exists(path) && io.Fonts->AddFontFromFileTTF(path, kFontSize * scale)) {
            loaded = true;
            break;
        }
    if (!loaded) {
        ImFontConfig config;
        config.SizePixels = 13.0f * scale;
        io.Fonts->AddFontDefault(&config);
    }
}

}  // namespace fsot::ui
