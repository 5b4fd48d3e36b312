// Files as the studio handles them: dialog listings and completion, the paths a save refuses,
// the native dialogs' command lines, the settings file, the scene made for an image.
#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <thread>

#include "app/studio/image_scene.h"
#include "app/studio/native_file_dialog.h"
#include "app/studio/studio_settings.h"
#include "core/error.h"
#include "core/scene_json.h"
#include "tests/catch.h"
#include "ui/file_browser.h"
#include "ui/file_paths.h"

using namespace fsot;
namespace fs = std::filesystem;

namespace {

// A fresh folder under the test's working folder, removed at the end.
struct TempFolder {
    explicit TempFolder(const std::string& name) : path(fs::absolute("files_test_" + name)) {
        fs::remove_all(path);
        fs::create_directories(path);
    }
    ~TempFolder() { fs::remove_all(path); }
    void touch(const std::string& name) const { std::ofstream(path / name) << "x\n"; }
    std::string operator/(const std::string& name) const { return (path / name).string(); }
    fs::path path;
};

}  // namespace

TEST_CASE("a folder lists folders first, then the files a dialog accepts, by name") {
    TempFolder t("list");
    fs::create_directories(t.path / "scenes");
    fs::create_directories(t.path / "Assets");
    t.touch("b.json");
    t.touch("A.JSON");
    t.touch("notes.txt");
    t.touch(".hidden.json");
    auto entries = ui::list_folder(t.path.string(), {".json"});
    REQUIRE(entries.size() == 4);
    CHECK(entries[0].name == "Assets");
    CHECK(entries[0].is_folder);
    CHECK(entries[1].name == "scenes");
    CHECK(entries[2].name == "A.JSON");
    CHECK(entries[3].name == "b.json");
    CHECK(ui::list_folder(t.path.string(), {}).size() == 5);
    CHECK(ui::list_folder(t / "missing", {}).empty());
}

TEST_CASE("Tab completes a path to the longest prefix its folder holds") {
    TempFolder t("complete");
    fs::create_directories(t.path / "scenes");
    t.touch("stipple-camera.json");
    t.touch("stipple-cmyk.json");
    t.touch("two.json");
    const std::string base = t.path.string() + "/";
    CHECK(ui::complete_path(base + "st", {".json"}) == base + "stipple-c");
    CHECK(ui::complete_path(base + "stipple-ca", {".json"}) == base + "stipple-camera.json");
    CHECK(ui::complete_path(base + "sc", {".json"}) == base + "scenes/");  // a folder gets its '/'
    CHECK(ui::complete_path(base + "x", {".json"}) == base + "x");         // nothing matches
    CHECK(ui::complete_path(base + "tw", {".png"}) == base + "tw");        // filtered out
}

TEST_CASE("a save refuses a folder, a path ending in '/', and a missing folder") {
    TempFolder t("save");
    fs::create_directories(t.path / "out");
    CHECK(ui::save_path_problem(t / "out/points.txt").empty());
    CHECK(ui::save_path_problem(t / "out").find("is a folder") != std::string::npos);
    CHECK(ui::save_path_problem(t / "out/points.txt/").find("is a folder") != std::string::npos);
    CHECK(ui::save_path_problem(t / "missing/points.txt").find("does not exist") !=
          std::string::npos);
    CHECK_FALSE(ui::save_path_problem("").empty());
    CHECK_FALSE(fs::exists(t.path / "missing"));  // checking makes nothing
}

TEST_CASE("the studio's file dialog takes typed paths relative to the folder it shows") {
    CHECK(ui::resolve_in_folder("/data/scenes", "a.json") == "/data/scenes/a.json");
    CHECK(ui::resolve_in_folder("/data/scenes", "../images/c.png") == "/data/images/c.png");
    CHECK(ui::resolve_in_folder("/data/scenes", "/tmp/x.json") == "/tmp/x.json");
    CHECK(ui::resolve_in_folder("/data/scenes", "out/") == "/data/scenes/out/");
    CHECK(ui::resolve_in_folder("/data/scenes", "") == "/data/scenes");
}

TEST_CASE("zenity and kdialog are asked with the request's title, folder and filter") {
    ui::FileRequest open = ui::open_scene_request();
    auto z = studio::dialog_command(studio::DialogTool::Zenity, open, "/data/");
    REQUIRE(z.size() >= 4);
    CHECK(z[0] == "zenity");
    CHECK(z[1] == "--file-selection");
    CHECK(std::find(z.begin(), z.end(), "--filename=/data/") != z.end());
    CHECK(std::find(z.begin(), z.end(), "--save") == z.end());
    bool filter = false;
    for (const auto& a : z)
        filter |= a.rfind("--file-filter=Scenes and images | *.json *.png", 0) == 0;
    CHECK(filter);

    ui::FileRequest save = ui::export_points_request("two-class");
    CHECK(save.name == "two-class.txt");
    z = studio::dialog_command(studio::DialogTool::Zenity, save, "/out/two-class.txt");
    CHECK(std::find(z.begin(), z.end(), "--save") != z.end());
    CHECK(std::find(z.begin(), z.end(), "--confirm-overwrite") != z.end());
    auto k = studio::dialog_command(studio::DialogTool::Kdialog, save, "/out/two-class.txt");
    REQUIRE(k.size() == 6);
    CHECK(k[0] == "kdialog");
    CHECK(k[3] == "--getsavefilename");
    CHECK(k[4] == "/out/two-class.txt");
    CHECK(k[5] == "Point files (*.txt *.csv *.npy *.bin)");
    CHECK(studio::find_dialog_tool("builtin") == studio::DialogTool::None);
}

TEST_CASE("a native dialog's answer is its output; a cancelled one (status 1) is empty") {
    studio::NativeFileDialog chosen({"sh", "-c", "echo /data/scene.json"});
    std::optional<std::string> answer;
    for (int k = 0; k < 500 && !answer; ++k) {
        answer = chosen.poll();
        if (!answer) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    REQUIRE(answer);
    CHECK(*answer == "/data/scene.json");
    studio::NativeFileDialog cancelled({"sh", "-c", "exit 1"});
    answer.reset();
    for (int k = 0; k < 500 && !answer; ++k) {
        answer = cancelled.poll();
        if (!answer) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    REQUIRE(answer);
    CHECK(answer->empty());
    CHECK_THROWS_AS(studio::NativeFileDialog({"no-such-dialog-tool-here"}), Error);
}

TEST_CASE("settings survive a round trip; a broken file gives the defaults and says why") {
    TempFolder t("settings");
    studio::StudioSettings s;
    for (int k = 0; k < 12; ++k) s.add_recent(t / ("scene" + std::to_string(k) + ".json"));
    s.add_recent(t / "scene3.json");  // again: moves to the front, once
    s.export_folder = t.path.string();
    s.layout.left = 401;
    s.layout.plots = 222;
    s.ui_scale = 1.5f;
    const std::string path = t / "config/fsot-studio/settings.json";
    studio::save_settings(s, path);
    std::string problem;
    studio::StudioSettings back = studio::load_settings(path, &problem);
    CHECK(problem.empty());
    REQUIRE(back.recent.size() == studio::StudioSettings::kRecent);
    CHECK(back.recent[0] == t / "scene3.json");
    CHECK(back.recent[1] == t / "scene11.json");
    CHECK(back.export_folder == s.export_folder);
    CHECK(back.layout == s.layout);
    CHECK(back.ui_scale == 1.5f);

    std::ofstream(path) << "{ not json";
    back = studio::load_settings(path, &problem);
    CHECK(problem.find("ignored") != std::string::npos);
    CHECK(back.recent.empty());
    problem.clear();
    back = studio::load_settings(t / "none.json", &problem);  // no file yet: defaults, silently
    CHECK(problem.empty());
}

TEST_CASE("an image opens as the stippling `fsot stipple` makes of it") {
    TempFolder t("image");
    const std::string image = t / "camera.pgm";
    {
        std::ofstream out(image, std::ios::binary);  // a 4x4 grey ramp (PGM reads in any build)
        out << "P5\n4 4\n255\n";
        for (int k = 0; k < 16; ++k) out.put(char(k * 16));
    }
    CHECK(studio::is_image_path(image));
    CHECK(studio::is_image_path("a/B.JPEG"));
    CHECK_FALSE(studio::is_image_path("scene.json"));
    const StippleScene st = studio::stipple_scene_for_image(image);
    const Scene& s = st.scene;
    REQUIRE(s.classes.size() == 1);
    CHECK(s.name == "stipple-camera");
    CHECK(s.points.count == 4096);
    CHECK(s.classes[0].target.kind == TargetKind::Image);
    CHECK(s.classes[0].target.invert);
    CHECK(s.classes[0].target.channel == ImageChannel::Luminance);
    CHECK(s.classes[0].target.levels == Levels::automatic());
    // The loader reads it back as it is (relative image path, the image's folder as base).
    Scene back = scene_from_json(scene_to_json(s), s.base_dir);
    CHECK(scene_to_json(back) == scene_to_json(s));
    // The very scene the command writes with its defaults (--scene-out beside the image).
    const std::string written = t / "stipple.json";
    const std::string command = std::string(FSOT_CLI) + " stipple " + image +
                                " --iterations 0 --quiet -o " + (t / "points.txt") +
                                " --scene-out " + written;
    REQUIRE(std::system(command.c_str()) == 0);
    Scene cli = load_scene(written);
    CHECK(cli.optimizer.iterations == 0);  // the override (the test runs none), else the same
    cli.optimizer.iterations = s.optimizer.iterations;
    CHECK(scene_to_json(cli) == scene_to_json(s));
    CHECK_THROWS_AS(studio::stipple_scene_for_image("no-such-image.png"), Error);
}
