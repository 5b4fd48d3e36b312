#include "ui/class_palette.h"

#include <algorithm>
#include <cctype>

namespace fsot::ui {
namespace {

struct NamedColor {
    const char* name;
    Rgb color;
};
// Tones lightened for a dark background: pure primaries look harsh and blue ones vanish.
constexpr NamedColor kNamed[] = {
    {"red", {0.93f, 0.33f, 0.31f}},    {"green", {0.36f, 0.80f, 0.40f}},
    {"blue", {0.32f, 0.58f, 0.98f}},   {"cyan", {0.25f, 0.82f, 0.90f}},
    {"c", {0.25f, 0.82f, 0.90f}},      {"magenta", {0.90f, 0.35f, 0.80f}},
    {"m", {0.90f, 0.35f, 0.80f}},      {"yellow", {0.96f, 0.84f, 0.30f}},
    {"y", {0.96f, 0.84f, 0.30f}},      {"black", {0.80f, 0.80f, 0.82f}},
    {"k", {0.80f, 0.80f, 0.82f}},      {"orange", {0.98f, 0.60f, 0.25f}},
    {"purple", {0.66f, 0.48f, 0.95f}}, {"pink", {0.97f, 0.55f, 0.70f}},
    {"white", {0.92f, 0.92f, 0.94f}},  {"grey", {0.62f, 0.63f, 0.66f}},
    {"gray", {0.62f, 0.63f, 0.66f}},   {"brown", {0.74f, 0.52f, 0.36f}},
    {"violet", {0.78f, 0.50f, 0.98f}}, {"teal", {0.30f, 0.82f, 0.80f}},
    {"lime", {0.72f, 0.92f, 0.32f}},
};

constexpr Rgb kPalette[] = {
    {0.40f, 0.70f, 0.98f},  // sky blue
    {0.98f, 0.55f, 0.30f},  // orange
    {0.42f, 0.82f, 0.50f},  // green
    {0.93f, 0.38f, 0.45f},  // rose
    {0.70f, 0.55f, 0.96f},  // violet
    {0.95f, 0.82f, 0.35f},  // yellow
    {0.30f, 0.82f, 0.80f},  // teal
    {0.94f, 0.56f, 0.78f},  // pink
    {0.72f, 0.62f, 0.48f},  // tan
    {0.75f, 0.77f, 0.80f},  // grey
};

}  // namespace

Rgb class_color(const std::string& name, int index) {
    std::string key = name;
    std::transform(key.begin(), key.end(), key.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    for (const auto& n : kNamed)
        if (key == n.name) return n.color;
    const int count = int(sizeof(kPalette) / sizeof(kPalette[0]));
    return kPalette[((index % count) + count) % count];
}

std::uint32_t pack_rgba8(Rgb color, float alpha) {
    auto byte = [](float v) { return std::uint32_t(std::clamp(v, 0.0f, 1.0f) * 255.0f + 0.5f); };
    return byte(color.r) | byte(color.g) << 8 | byte(color.b) << 16 | byte(alpha) << 24;
}

}  // namespace fsot::ui
