// The app's side of commands (app/studio/run_commands.cpp) on a real StudioContext, in an
// offscreen EGL context (no display): unsaved changes are asked about, files are written only
// where the user can see they go.
#if FSOT_HAVE_EGL
#include <filesystem>

#include "app/studio/egl_offscreen_window.h"
#include "app/studio/image_scene.h"
#include "app/studio/run_commands.h"
#include "app/studio/studio_context.h"
#include "core/error.h"
#include "core/image.h"
#include "core/point_io.h"
#include "core/presets.h"
#include "core/scene_json.h"
#include "core/stipple_scene.h"
#include "tests/catch.h"

using namespace fsot;
using namespace fsot::studio;
namespace fs = std::filesystem;

namespace {

StudioOptions headless_options() {
    StudioOptions o;
    o.frames = 1;  // headless: no settings file is read or written
    o.file_dialog = "builtin";
    return o;
}

void run(StudioContext& c, ui::Command command) {
    c.commands.push(std::move(command));
    run_commands(c);
}

void edit_weight(StudioContext& c, double weight) {
    Scene s = c.document.scene();
    s.classes[0].weight = weight;
    run(c, ui::EditScene{s, "weight", ""});
    REQUIRE(c.document.modified());
}

}  // namespace

TEST_CASE("quit, New, Open and a preset ask before they drop unsaved edits") {
    EglOffscreenWindow window(640, 480);
    StudioContext c(headless_options(), make_preset("two-class"), "");
    // Nothing to lose: a preset loads at once.
    run(c, ui::LoadPreset{"three-class"});
    CHECK(c.document.scene().name == "three-class");
    CHECK_FALSE(c.ui.unsaved.open_requested);

    edit_weight(c, 2.5);
    run(c, ui::Quit{});
    CHECK_FALSE(c.quit);
    CHECK(c.ui.unsaved.open_requested);
    CHECK(c.ui.unsaved.action == "quitting");
    run(c, ui::ResolveUnsaved{ui::UnsavedChoice::Cancel});
    CHECK_FALSE(c.quit);
    CHECK_FALSE(c.pending);
    CHECK(c.document.scene().classes[0].weight == 2.5);

    c.ui.unsaved = {};
    run(c, ui::NewScene{});
    CHECK(c.ui.unsaved.open_requested);
    CHECK(c.document.scene().name == "three-class");
    run(c, ui::ResolveUnsaved{ui::UnsavedChoice::Discard});
    CHECK(c.document.scene().name == "untitled");
    CHECK_FALSE(c.document.modified());

    // Save first: the scene has no file, so the app asks where; the chosen path saves it and
    // then the held-back command runs.
    edit_weight(c, 3.0);
    c.ui.unsaved = {};
    run(c, ui::LoadPreset{"blue-noise"});
    CHECK(c.ui.unsaved.open_requested);
    run(c, ui::ResolveUnsaved{ui::UnsavedChoice::Save});
    REQUIRE(c.ui.browser.open_requested);  // the builtin dialog (--file-dialog builtin)
    CHECK(c.ui.browser.request.mode == ui::FileRequest::Mode::Save);
    const std::string path = fs::absolute("unsaved_test_scene.json").string();
    run(c, c.ui.browser.request.make(path));
    CHECK(load_scene(path).classes[0].weight == 3.0);
    CHECK(c.document.scene().name == "blue-noise");
    fs::remove(path);

    // An undone edit is no change: quitting asks nothing.
    edit_weight(c, 4.0);
    run(c, ui::Undo{});
    CHECK_FALSE(c.document.modified());
    c.ui.unsaved = {};
    run(c, ui::Quit{});
    CHECK(c.quit);
    CHECK_FALSE(c.ui.unsaved.open_requested);
}

TEST_CASE("exports go only to a file in a folder that exists: no folder is ever made") {
    EglOffscreenWindow window(640, 480);
    StudioContext c(headless_options(), make_preset("two-class"), "");
    auto snapshot = std::make_shared<PointSnapshot>();
    snapshot->points = white_noise(c.document.scene().points.count, 2, 7);
    snapshot->count = snapshot->points.size();
    c.snapshot = c.host_snapshot = snapshot;
    const fs::path folder = fs::absolute("export_test");
    fs::remove_all(folder);
    fs::create_directories(folder);

    c.notices = {};
    run(c, ui::ExportPoints{(folder / "points.txt/").string()});  // a typo once taken for a folder
    REQUIRE(c.notices.latest());
    CHECK(c.notices.latest()->level == ui::Notice::Level::Error);
    CHECK(c.notices.latest()->text.find("is a folder") != std::string::npos);
    CHECK_FALSE(fs::exists(folder / "points.txt"));

    run(c, ui::ExportPoints{(folder / "missing" / "points.txt").string()});
    CHECK(c.notices.latest()->text.find("does not exist") != std::string::npos);
    CHECK_FALSE(fs::exists(folder / "missing"));

    run(c, ui::ExportPoints{(folder / "points.txt").string()});
    CHECK(c.notices.latest()->level == ui::Notice::Level::Info);
    CHECK(fs::is_regular_file(folder / "points.txt"));
    // The next export dialog starts where this one went.
    CHECK(fs::equivalent(c.start_folder(ui::FileRequest::Place::Export), folder));

    run(c, ui::SaveScene{(folder / "nowhere" / "scene.json").string()});
    CHECK(c.notices.latest()->level == ui::Notice::Level::Error);
    CHECK_FALSE(fs::exists(folder / "nowhere"));
    fs::remove_all(folder);
}

TEST_CASE("a dropped point file becomes the optimizer's points and the scene's count") {
    EglOffscreenWindow window(640, 480);
    StudioContext c(headless_options(), make_preset("two-class"), "");
    send_scene(c);
    const std::string path = fs::absolute("dropped_points.txt").string();
    write_points(path, white_noise(300, 2, 5), c.document.scene());
    handle_dropped_file(c, path);
    run_commands(c);
    c.optimizer.wait_idle();
    CHECK(c.document.scene().points.count == 300);
    auto latest = c.optimizer.latest();
    REQUIRE(latest);
    CHECK(latest->points.size() == 300);
    fs::remove(path);
    handle_dropped_file(c, "notes.md");
    CHECK(c.notices.latest()->level == ui::Notice::Level::Error);
}
TEST_CASE(
    "a dropped image opens as a stippling; the stippling panel remakes it with the generator") {
    EglOffscreenWindow window(640, 480);
    StudioContext c(headless_options(), make_preset("two-class"), "");
    send_scene(c);
    const fs::path folder = fs::absolute("stipple_drop_test");
    fs::create_directories(folder);
    const std::string image = (folder / "waves.ppm").string();
    std::vector<unsigned char> px;  // 60 x 30 (2:1): a colour gradient, every ink present
    for (int y = 0; y < 30; ++y)
        for (int x = 0; x < 60; ++x)
            for (int k : {x * 4, 128 + y * 2, 250 - x * 2})
                px.push_back(static_cast<unsigned char>(k));
    write_image_8bit(image, 60, 30, 3, px);
    handle_dropped_file(c, image);
    run_commands(c);
    REQUIRE(c.stipple.active());
    // the scene `fsot stipple` makes with its defaults
    CHECK(scene_to_json(c.document.scene()) == scene_to_json(stipple_scene_for_image(image).scene));
    // its points start from draws of the density: all on the image (y <= 1/2), where white
    // noise would put half of them above it
    c.optimizer.wait_idle();
    auto latest = c.optimizer.latest();
    REQUIRE(latest);
    REQUIRE(latest->points.size() == 4096);
    std::size_t above = 0;
    for (std::size_t i = 0; i < latest->points.size(); ++i)
        above += latest->points.at(i, 1) > 0.5 + 1e-9;
    CHECK(above == 0);

    // CMYK from the panel: the generator's classes, the inks in the paper view
    StippleSettings cmyk = c.stipple.panel_info().settings;
    cmyk.colours = parse_stipple_colours("cmyk");
    cmyk.auto_gamma = false;
    run(c, ui::Restipple{cmyk, "stippling colours", ""});
    REQUIRE(c.stipple.active());
    const std::size_t inks = c.stipple.drawing()->inks.size();
    CHECK(inks >= 3);
    CHECK(c.document.scene().classes.size() == (std::size_t(1) << inks) - 1);
    CHECK(scene_to_json(c.document.scene())["classes"] ==
          scene_to_json(make_stipple_scene(cmyk).scene)["classes"]);
    // levels from the panel, then undo: the state follows the document back to mono
    StippleSettings fixed = cmyk;
    fixed.levels = Levels::fixed(0.2, 0.8);
    run(c, ui::Restipple{fixed, "stippling levels", ""});
    CHECK(c.stipple.panel_info().settings.levels == Levels::fixed(0.2, 0.8));
    run(c, ui::Undo{});
    run(c, ui::Undo{});
    c.stipple.follow(c.document.scene(), c.document.revision());
    CHECK(c.stipple.panel_info().settings.colours.channels.size() == 1);
    CHECK(c.stipple.drawing()->inks.size() == 1);
    // a scene that is no stippling has none
    run(c, ui::LoadPreset{"blue-noise"});
    CHECK_FALSE(c.stipple.is_stippling());
    fs::remove_all(folder);
}
#endif
