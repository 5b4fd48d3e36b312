// The class panel driven through a headless ImGui context (no window, no GL): clicks land on
// the widgets the panel records, as the GUI tests click them in the real window.
#include <imgui.h>

#include <string>

#include "core/presets.h"
#include "tests/catch.h"
#include "ui/class_panel.h"
#include "ui/commands.h"
#include "ui/file_request.h"

using namespace fsot;

namespace {

// One ImGui context for a test: a 1200x900 display, the default font, no backend.
struct HeadlessUi {
    HeadlessUi() {
        ImGui::CreateContext();
        ImGuiIO& io = ImGui::GetIO();
        io.DisplaySize = ImVec2(1200, 900);
        io.IniFilename = nullptr;
        unsigned char* pixels = nullptr;
        int w = 0, h = 0;
        io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);
    }
    ~HeadlessUi() { ImGui::DestroyContext(); }

    // One frame of the class panel in a window covering the display.
    void frame(ui::ClassPanelState& state, const Scene& scene, ui::CommandQueue& commands,
               ui::LayoutProbe& probe) {
        ImGui::GetIO().DeltaTime = 1.0f / 60;
        ImGui::NewFrame();
        probe.clear();
        ImGui::SetNextWindowPos(ImVec2(0, 0));
        ImGui::SetNextWindowSize(ImVec2(420, 900));
        ImGui::Begin("Classes");
        ui::class_panel(state, scene, commands, files, &probe);
        ImGui::End();
        ImGui::Render();
    }

    // Presses and releases the left button over a recorded widget (two frames).
    void click(const std::string& name, ui::ClassPanelState& state, const Scene& scene,
               ui::CommandQueue& commands, ui::LayoutProbe& probe) {
        REQUIRE(probe.widgets().count(name));
        const auto r = probe.rects().at(name);
        ImGuiIO& io = ImGui::GetIO();
        io.MousePos = ImVec2((r.x0 + r.x1) / 2, (r.y0 + r.y1) / 2);
        io.MouseDown[0] = true;
        frame(state, scene, commands, probe);
        io.MouseDown[0] = false;
        frame(state, scene, commands, probe);
    }

    ui::FileRequests files;
};

bool recorded_with_prefix(const ui::LayoutProbe& probe, const std::string& prefix) {
    for (const auto& [name, kind] : probe.widgets())
        if (name.rfind(prefix, 0) == 0) return true;
    return false;
}

}  // namespace

TEST_CASE("Add class: the editors never read the class before the scene has it") {
    HeadlessUi ui;
    const Scene scene = make_preset("two-class");
    ui::ClassPanelState state;
    ui::CommandQueue commands;
    ui::LayoutProbe probe;
    ui.frame(state, scene, commands, probe);
    REQUIRE(probe.widgets().count("classes.add_class"));
    CHECK(recorded_with_prefix(probe, "curve.0.handle."));

    // The click pushes the edit and selects the new class; the app applies the edit only
    // after the UI pass, so this frame's and the next frame's scene still have two classes.
    ui.click("classes.add_class", state, scene, commands, probe);
    auto pushed = commands.take();
    REQUIRE(pushed.size() == 1);
    const auto* edit = std::get_if<ui::EditScene>(&pushed[0]);
    REQUIRE(edit);
    CHECK(edit->scene.classes.size() == 3);
    CHECK(state.selected == 2);
    ui.frame(state, scene, commands, probe);
    // The function editor showed an existing class (the last), not class 2.
    CHECK(recorded_with_prefix(probe, "curve.1.handle."));
    CHECK_FALSE(recorded_with_prefix(probe, "curve.2."));

    // Once the scene has it, the new class is the one edited.
    ui.frame(state, edit->scene, commands, probe);
    CHECK(recorded_with_prefix(probe, "curve.2.handle."));
    CHECK(probe.duplicates().empty());
}

TEST_CASE("removing a class keeps the selection on the class it was on") {
    HeadlessUi ui;
    const Scene scene = make_preset("three-class");
    ui::ClassPanelState state;
    state.selected = 2;
    ui::CommandQueue commands;
    ui::LayoutProbe probe;
    ui.frame(state, scene, commands, probe);
    ui.click("classes.row.0.remove", state, scene, commands, probe);
    auto pushed = commands.take();
    REQUIRE(pushed.size() == 1);
    const auto* edit = std::get_if<ui::EditScene>(&pushed[0]);
    REQUIRE(edit);
    REQUIRE(edit->scene.classes.size() == 2);
    CHECK(state.selected == 1);
    CHECK(edit->scene.classes[state.selected].name == scene.classes[2].name);
}
