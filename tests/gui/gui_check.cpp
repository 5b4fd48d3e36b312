// Checks for the GUI tests: what a screenshot shows, where a widget is, what a saved scene
// holds. Exit status 0 when the check passes, 1 (with the reason) when it fails.
//   fsot_gui_check screenshot SHOT.png LAYOUT.json
//   fsot_gui_check points-visible SHOT.png LAYOUT.json
//   fsot_gui_check rect-center LAYOUT.json NAME            prints "x y" (window pixels)
//   fsot_gui_check notice-is-error SHOT.png LAYOUT.json    the status bar's notice is in red
//   fsot_gui_check function-changed PRESET SAVED.json CLASS
//   fsot_gui_check function-same PRESET SAVED.json CLASS
#include <stb_image.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "core/presets.h"
#include "core/scene_json.h"

namespace {

using json = nlohmann::json;

struct Shot {
    int width = 0, height = 0;
    std::vector<unsigned char> rgba;
    const unsigned char* at(int x, int y) const { return &rgba[(std::size_t(y) * width + x) * 4]; }
};

struct Rect {
    int x0, y0, x1, y1;
    int area() const { return std::max(0, x1 - x0) * std::max(0, y1 - y0); }
};

[[noreturn]] void fail(const std::string& why) {
    std::fprintf(stderr, "FAIL: %s\n", why.c_str());
    std::exit(1);
}

Shot load_png(const std::string& path) {
    Shot s;
    int channels = 0;
    unsigned char* data = stbi_load(path.c_str(), &s.width, &s.height, &channels, 4);
    if (!data) fail("cannot read screenshot " + path);
    s.rgba.assign(data, data + std::size_t(s.width) * s.height * 4);
    stbi_image_free(data);
    return s;
}

json load_json(const std::string& path) {
    std::ifstream in(path);
    if (!in) fail("cannot read " + path);
    return json::parse(in);
}

Rect rect(const json& layout, const std::string& name, const Shot* clip = nullptr) {
    if (!layout["rects"].contains(name)) fail("the layout has no widget '" + name + "'");
    const json& r = layout["rects"][name];
    Rect out{int(std::ceil(r[0].get<double>())), int(std::ceil(r[1].get<double>())),
             int(r[2].get<double>()), int(r[3].get<double>())};
    if (clip) {
        out.x0 = std::max(out.x0, 0);
        out.y0 = std::max(out.y0, 0);
        out.x1 = std::min(out.x1, clip->width);
        out.y1 = std::min(out.y1, clip->height);
    }
    return out;
}

// Pixels of `r` for which `pred(r, g, b)` holds, as a fraction of its area.
template <class F>
double fraction(const Shot& shot, const Rect& r, F pred) {
    long hits = 0;
    for (int y = r.y0; y < r.y1; ++y)
        for (int x = r.x0; x < r.x1; ++x) {
            const unsigned char* p = shot.at(x, y);
            hits += pred(p[0], p[1], p[2]);
        }
    return r.area() ? double(hits) / r.area() : 0.0;
}

bool reddish(int r, int g, int b) { return r > 150 && g < 140 && b < 140 && r > g + 60; }
bool bluish(int r, int, int b) { return b > 160 && r < 150 && b > r + 60; }
bool bright(int r, int g, int b) { return r + g + b > 240; }

void check_points(const Shot& shot, const json& layout, bool two_colours) {
    Rect view = rect(layout, "points.view", &shot);
    if (view.area() < 100 * 100) fail("the points view is too small");
    double red = fraction(shot, view, reddish), blue = fraction(shot, view, bluish),
           lit = fraction(shot, view, bright);
    std::printf("points view %dx%d: %.1f%% red, %.1f%% blue, %.1f%% lit\n", view.x1 - view.x0,
                view.y1 - view.y0, 100 * red, 100 * blue, 100 * lit);
    if (two_colours && (red < 0.02 || blue < 0.02))
        fail("the points view does not show both classes' points");
    if (lit < 0.03) fail("the points view shows almost nothing");
}

void check_spectra(const Shot& shot, const json& layout) {
    int images = 0;
    for (auto it = layout["rects"].begin(); it != layout["rects"].end(); ++it) {
        const std::string name = it.key();
        if (name.rfind("spectrum.", 0) != 0 || name.size() < 6 ||
            name.substr(name.size() - 6) != ".image")
            continue;
        Rect r = rect(layout, name, &shot);
        double sum = 0, sum2 = 0, centre = 0;
        long n = 0, nc = 0;
        const double cx = (r.x0 + r.x1) / 2.0, cy = (r.y0 + r.y1) / 2.0, rc = (r.x1 - r.x0) * 0.12;
        for (int y = r.y0; y < r.y1; ++y)
            for (int x = r.x0; x < r.x1; ++x) {
                const unsigned char* p = shot.at(x, y);
                double v = (p[0] + p[1] + p[2]) / 3.0;
                sum += v;
                sum2 += v * v;
                ++n;
                if (std::hypot(x - cx, y - cy) < rc) {
                    centre += v;
                    ++nc;
                }
            }
        double mean = sum / n, sd = std::sqrt(std::max(0.0, sum2 / n - mean * mean));
        centre /= std::max(1L, nc);
        std::printf("%s: mean %.1f, sd %.1f, centre %.1f\n", name.c_str(), mean, sd, centre);
        if (sd < 10) fail(name + " has no structure (sd " + std::to_string(sd) + ")");
        if (mean < 30) fail(name + " is nearly black");
        // Blue noise: the low frequencies around DC are darker than the spectrum overall.
        if (!(centre < mean)) fail(name + ": the low frequencies are not darker than average");
        const std::string plot = name.substr(0, name.size() - 6) + ".plot";
        Rect pr = rect(layout, plot, &shot);
        double line = fraction(shot, pr, [](int r, int, int b) { return b > 150 && b > r + 40; }) +
                      fraction(shot, pr, reddish);
        std::printf("%s: %.2f%% curve pixels\n", plot.c_str(), 100 * line);
        if (line < 0.002) fail(plot + " shows no curve");
        ++images;
    }
    if (images == 0) fail("the screenshot shows no spectrum panel");
}

}  // namespace

int main(int argc, char** argv) {
    const std::string cmd = argc > 1 ? argv[1] : "";
    if ((cmd == "screenshot" || cmd == "points-visible") && argc == 4) {
        Shot shot = load_png(argv[2]);
        json layout = load_json(argv[3]);
        check_points(shot, layout, cmd == "screenshot");
        if (cmd == "screenshot") check_spectra(shot, layout);
        std::printf("PASS\n");
        return 0;
    }
    if (cmd == "notice-is-error" && argc == 4) {
        Shot shot = load_png(argv[2]);
        const Rect r = rect(load_json(argv[3]), "status.notice", &shot);
        // the theme's error red (255, 107, 102) in the text's pixels; notes are grey
        int red = 0;
        for (int y = r.y0; y < r.y1; ++y)
            for (int x = r.x0; x < r.x1; ++x) {
                const unsigned char* p = shot.at(x, y);
                red += p[0] > 160 && p[0] > p[1] + 60 && p[0] > p[2] + 60;
            }
        if (red < 10)
            fail("the status bar's notice is not an error (" + std::to_string(red) +
                 " red pixels)");
        std::printf("PASS\n");
        return 0;
    }
    if (cmd == "rect-center" && argc == 4) {
        Rect r = rect(load_json(argv[2]), argv[3]);
        std::printf("%d %d\n", (r.x0 + r.x1) / 2, (r.y0 + r.y1) / 2);
        return 0;
    }
    if ((cmd == "function-changed" || cmd == "function-same") && argc == 5) {
        const int t = std::atoi(argv[4]);
        fsot::Scene preset = fsot::make_preset(argv[2]);
        fsot::Scene saved;
        try {
            saved = fsot::load_scene(argv[3]);
        } catch (const std::exception& e) {
            fail(std::string("the saved scene does not load: ") + e.what());
        }
        json before = fsot::scene_to_json(preset)["classes"][t]["function"];
        json after = fsot::scene_to_json(saved)["classes"][t]["function"];
        std::printf("before: %s\nafter:  %s\n", before.dump().c_str(), after.dump().c_str());
        if (cmd == "function-changed" && before == after)
            fail("the saved class function is unchanged");
        if (cmd == "function-same" && before != after)
            fail("the saved class function differs from the preset's");
        std::printf("PASS\n");
        return 0;
    }
    std::fprintf(stderr, "usage: see the top of tests/gui/gui_check.cpp\n");
    return 2;
}
