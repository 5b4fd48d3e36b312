#include "app/studio/run_commands.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <random>

#include "app/studio/image_scene.h"
#include "core/analysis/analysis_files.h"
#include "core/error.h"
#include "core/image.h"
#include "core/point_io.h"
#include "core/presets.h"
#include "core/scene_json.h"
#include "core/stipple_scene.h"
#include "ui/file_paths.h"

namespace fsot::studio {
namespace {

namespace fs = std::filesystem;

std::string extension(const std::string& path) {
    std::string ext = fs::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    return ext;
}

// Files are written only where the user can see they will go: never into a new folder, and
// never over a folder ("out/points.txt/" made a directory once).
void check_writable(const std::string& what, const std::string& path) {
    if (std::string problem = ui::save_path_problem(path); !problem.empty())
        throw Error(what + ": " + problem);
}

void remember_export(StudioContext& c, const std::string& path) {
    c.settings.export_folder = fs::absolute(ui::folder_of(path)).lexically_normal().string();
    c.save_settings();
}

void remember_recent(StudioContext& c, const std::string& path) {
    c.settings.add_recent(path);
    c.save_settings();
}

// A new document (file, image or preset): fresh spectra sections, the first class selected.
void adopt(StudioContext& c, const Scene& scene, const std::string& what, const std::string& path) {
    c.document.replace(scene, what, path);
    ui::reset_sections(c.ui.spectra, c.document.scene());
    c.ui.classes = ui::ClassPanelState{};
    c.ui.points.filter = ui::PointFilter{};
    c.ui.points.camera = ui::PointViewCamera{};
    send_scene(c);
    start_points(c);
}

// The stippling panel's change: the generator makes the classes again from the new settings
// (the scene keeps its name, seed, backend and threads), and the points start again from
// the new density.
void restipple(StudioContext& c, const ui::Restipple& cmd) {
    StippleScene made = make_stipple_scene(cmd.settings);
    const Scene& now = c.document.scene();
    Scene edited = made.scene;
    edited.name = now.name;
    edited.optimizer.seed = now.optimizer.seed;
    edited.optimizer.backend = now.optimizer.backend;
    edited.optimizer.threads = now.optimizer.threads;
    const std::size_t classes_before = now.classes.size();
    c.document.apply(edited, cmd.what, cmd.gesture);
    made.scene = c.document.scene();
    c.stipple.adopt(std::move(made), cmd.settings, c.document.revision());
    if (c.document.scene().classes.size() != classes_before)
        ui::reset_sections(c.ui.spectra, c.document.scene());
    send_scene(c);
    start_points(c);
}

void transport(StudioContext& c, ui::TransportAction action) {
    switch (action) {
    case ui::TransportAction::Play: c.optimizer.play(); break;
    case ui::TransportAction::Pause: c.optimizer.pause(); break;
    case ui::TransportAction::TogglePlay:
        if (c.optimizer.running())
            c.optimizer.pause();
        else
            c.optimizer.play();
        break;
    case ui::TransportAction::Step: c.optimizer.step(1); break;
    case ui::TransportAction::Reset:
        send_scene(c);
        c.optimizer.reset(c.document.scene().optimizer.seed);
        c.convergence.clear();
        c.has_loss = false;
        start_points(c);
        break;
    case ui::TransportAction::Reseed: {
        Scene edited = c.document.scene();
        std::random_device entropy;
        edited.optimizer.seed = (std::uint64_t(entropy()) << 20 ^ entropy()) & 0x7fffffffu;
        c.document.apply(edited, "reseed");
        send_scene(c);
        c.optimizer.reset(edited.optimizer.seed);
        c.convergence.clear();
        c.has_loss = false;
        start_points(c);
        c.note(ui::Notice::Level::Info, "new seed " + std::to_string(edited.optimizer.seed));
        break;
    }
    }
}

void run(StudioContext& c, const ui::Command& command, bool confirmed);

void run_pending(StudioContext& c) {
    if (!c.pending) return;
    ui::Command pending = std::move(*c.pending);
    c.pending.reset();
    run(c, pending, true);
}

void save(StudioContext& c, const ui::SaveScene& cmd) {
    const std::string path = !cmd.path.empty()            ? cmd.path
                             : !c.document.path().empty() ? c.document.path()
                                                          : c.options.save_path;
    if (path.empty()) {  // never saved: ask where, as desktop apps do
        c.ui.files.ask(
            ui::save_scene_request(c.document.path(), c.document.scene().name, cmd.then_pending));
        return;
    }
    check_writable("save", path);
    c.document.save(path);
    remember_recent(c, path);
    c.note(ui::Notice::Level::Info, "saved the scene to " + path);
    if (cmd.then_pending) run_pending(c);
}

// Image targets named relative to the scene's folder, made absolute: the scene can then be
// saved anywhere.
void absolute_images(TargetSpec& target, const std::string& base_dir) {
    if (target.kind == TargetKind::Image && fs::path(target.path).is_relative())
        target.path = (fs::absolute(base_dir) / target.path).lexically_normal().string();
    for (auto& component : target.components) absolute_images(component.target, base_dir);
}

void open(StudioContext& c, const std::string& path, bool as_copy) {
    if (as_copy) {
        Scene scene = load_scene(path);
        for (ClassSpec& cls : scene.classes) absolute_images(cls.target, scene.base_dir);
        adopt(c, scene, "open a copy of " + path, "");
        return;
    }
    if (is_image_path(path)) {
        StippleScene made = stipple_scene_for_image(path);
        for (const std::string& n : made.notices) c.note(ui::Notice::Level::Info, n);
        adopt(c, made.scene, "open " + path, "");
        c.note(ui::Notice::Level::Info,
               "a stippling of " + path +
                   " as `fsot stipple` makes it (Classes > Stippling changes its colours, levels "
                   "and gamma); save it to keep it");
    } else {
        adopt(c, load_scene(path), "open " + path, path);
    }
    remember_recent(c, path);
}

void export_points(StudioContext& c, const std::string& path) {
    // The latest points on the host (with CUDA interop they may trail the screen by up to a
    // fifth of a second while running; a pause brings the last ones).
    const auto points = c.host_snapshot ? c.host_snapshot : c.snapshot;
    if (!points || !points->has_host_points) throw Error("no points to export yet");
    check_writable("export", path);
    point_format_from_path(path);  // refuses an unknown extension before touching the disk
    write_points(path, points->points, c.document.scene());
    remember_export(c, path);
    c.note(ui::Notice::Level::Info,
           "exported " + std::to_string(points->points.size()) + " points to " + path);
}

void export_spectrum(StudioContext& c, int id, const std::string& path) {
    auto result = c.spectrum_views.result(id);
    if (!result || !result->error.empty()) throw Error("this spectrum has no result to export yet");
    const std::string ext = extension(path);
    if (ext != ".png" && ext != ".csv")
        throw Error("spectrum export '" + path + "': use .png (image) or .csv (radial average)");
    check_writable("spectrum export", path);
    if (ext == ".png")
        write_image_8bit(path, result->width, result->width, 4, result->rgba);
    else
        write_radial_csv(path, result->radial);
    remember_export(c, path);
    c.note(ui::Notice::Level::Info, "exported the spectrum to " + path);
}

// F12 and the menu: "<scene>-NNN.png" in the export folder, the first number not taken.
std::string screenshot_path(const StudioContext& c) {
    const std::string folder = c.start_folder(ui::FileRequest::Place::Export);
    const std::string stem =
        ui::probe_slug(c.document.scene().name.empty() ? "fsot-studio" : c.document.scene().name);
    for (int k = 1;; ++k) {
        char name[32];
        std::snprintf(name, sizeof name, "-%03d.png", k);
        const std::string path = (fs::path(folder) / (stem + name)).string();
        if (!fs::exists(path)) return path;
    }
}

void screenshot(StudioContext& c, const std::string& requested) {
    const std::string path = requested.empty() ? screenshot_path(c) : requested;
    if (extension(path) != ".png") throw Error("screenshot '" + path + "': use .png");
    check_writable("screenshot", path);
    c.screenshot_request = path;
    remember_export(c, path);
}

// Image paths in a scene are relative to its folder; a typed or dropped path is taken as
// given when it exists relative to the scene's folder, else made absolute.
std::string scene_image_path(const Scene& scene, const std::string& path) {
    fs::path p(path);
    if (p.is_absolute() || fs::exists(fs::path(scene.base_dir) / p)) return path;
    return fs::absolute(p).string();
}

void set_target_image(StudioContext& c, int t, const std::string& typed) {
    const Scene& scene = c.document.scene();
    if (t < 0 || t >= int(scene.classes.size())) throw Error("no class " + std::to_string(t));
    std::string path = scene_image_path(scene, typed);
    fs::path resolved =
        fs::path(path).is_absolute() ? fs::path(path) : fs::path(scene.base_dir) / path;
    read_image(resolved.string());  // a bad image is reported here and never reaches the scene
    Scene edited = scene;
    TargetSpec& target = edited.classes[t].target;
    if (target.kind == TargetKind::Image)
        target.path = path;
    else
        target = TargetSpec::image(path);
    c.document.apply(edited, "target image");
    c.settings.image_folder = fs::absolute(resolved.parent_path()).lexically_normal().string();
    c.save_settings();
    c.note(ui::Notice::Level::Info, "class '" + scene.classes[t].name + "' follows " + path);
}

// A point file dropped on the window: the optimizer goes on from those points (the scene
// takes their count).
void load_points(StudioContext& c, const std::string& path) {
    const Scene& scene = c.document.scene();
    PointSet points = read_points(path, scene.domain.dim);
    if (points.dim != scene.domain.dim)
        throw Error(path + ": points of dimension " + std::to_string(points.dim) +
                    ", the scene's are " + std::to_string(scene.domain.dim));
    if (points.size() != scene.points.count) {
        if (scene.points.coordinate == ClassCoordinate::Pixel)
            throw Error(path + ": " + std::to_string(points.size()) +
                        " points; this pixel scene has " + std::to_string(scene.points.count));
        Scene edited = scene;
        edited.points.count = points.size();
        c.document.apply(edited, "point count of " + path);
        send_scene(c);
    }
    c.optimizer.set_points(points);
    c.convergence.clear();
    c.has_loss = false;
    c.note(ui::Notice::Level::Info, "the optimizer goes on from the " +
                                        std::to_string(points.size()) + " points of " + path);
}

// Commands that drop the document (or the app): they wait for an answer when it has edits.
std::string dropping_action(const ui::Command& command) {
    if (std::holds_alternative<ui::Quit>(command)) return "quitting";
    if (std::holds_alternative<ui::NewScene>(command)) return "starting a new scene";
    if (auto* p = std::get_if<ui::LoadPreset>(&command)) return "loading the preset " + p->name;
    if (auto* o = std::get_if<ui::OpenScene>(&command))
        return "opening " + fs::path(o->path).filename().string();
    return "";
}

std::string document_title(const StudioContext& c) {
    if (!c.document.path().empty()) return fs::path(c.document.path()).filename().string();
    return c.document.scene().name.empty() ? "this scene" : "'" + c.document.scene().name + "'";
}

void resolve_unsaved(StudioContext& c, ui::UnsavedChoice choice) {
    switch (choice) {
    case ui::UnsavedChoice::Save: save(c, ui::SaveScene{"", true}); break;
    case ui::UnsavedChoice::Discard: run_pending(c); break;
    case ui::UnsavedChoice::Cancel: c.pending.reset(); break;
    }
}

void run(StudioContext& c, const ui::Command& command, bool confirmed) {
    if (!confirmed && c.document.modified()) {
        if (std::string action = dropping_action(command); !action.empty()) {
            c.pending = command;
            ui::ask_unsaved(c.ui.unsaved, document_title(c), action);
            return;
        }
    }
    std::visit(
        [&](const auto& cmd) {
            using T = std::decay_t<decltype(cmd)>;
            if constexpr (std::is_same_v<T, ui::Transport>)
                transport(c, cmd.action);
            else if constexpr (std::is_same_v<T, ui::SetStepBudget>)
                c.optimizer.set_budget_ms(cmd.milliseconds);
            else if constexpr (std::is_same_v<T, ui::EditScene>)
                c.document.apply(cmd.scene, cmd.what, cmd.gesture);
            else if constexpr (std::is_same_v<T, ui::Undo>)
                c.document.undo();
            else if constexpr (std::is_same_v<T, ui::Redo>)
                c.document.redo();
            else if constexpr (std::is_same_v<T, ui::NewScene>)
                adopt(c, new_scene(), "new scene", "");
            else if constexpr (std::is_same_v<T, ui::LoadPreset>)
                adopt(c, make_preset(cmd.name), "preset " + cmd.name, "");
            else if constexpr (std::is_same_v<T, ui::OpenScene>)
                open(c, cmd.path, cmd.as_copy);
            else if constexpr (std::is_same_v<T, ui::Quit>)
                c.quit = true;
            else if constexpr (std::is_same_v<T, ui::SaveScene>)
                save(c, cmd);
            else if constexpr (std::is_same_v<T, ui::ResolveUnsaved>)
                resolve_unsaved(c, cmd.choice);
            else if constexpr (std::is_same_v<T, ui::ClearRecent>) {
                c.settings.recent.clear();
                c.save_settings();
            } else if constexpr (std::is_same_v<T, ui::ExportPoints>)
                export_points(c, cmd.path);
            else if constexpr (std::is_same_v<T, ui::ExportSpectrum>)
                export_spectrum(c, cmd.panel_id, cmd.path);
            else if constexpr (std::is_same_v<T, ui::SaveScreenshot>)
                screenshot(c, cmd.path);
            else if constexpr (std::is_same_v<T, ui::SetTargetImage>)
                set_target_image(c, cmd.class_index, cmd.path);
            else if constexpr (std::is_same_v<T, ui::Restipple>)
                restipple(c, cmd);
            else if constexpr (std::is_same_v<T, ui::LoadPoints>)
                load_points(c, cmd.path);
        },
        command);
}

// A panel asked for a file: open the dialog where the request starts. Returns whether one
// had asked.
bool answer_file_request(StudioContext& c) {
    if (!c.ui.files.next) return false;
    ui::FileRequest request = std::move(*c.ui.files.next);
    c.ui.files.next.reset();
    c.file_dialogs.cancel();
    std::string notice;
    const std::string folder =
        request.folder.empty() ? c.start_folder(request.place) : request.folder;
    c.file_dialogs.start(request, folder, c.ui.browser, &notice);
    if (!notice.empty()) c.note(ui::Notice::Level::Warning, notice);
    return true;
}

}  // namespace

// A stippling starts from draws of its density, as `fsot stipple` does (the optimizer then
// only spreads them into blue noise); other scenes from the optimizer's white noise.
void start_points(StudioContext& c) {
    c.stipple.follow(c.document.scene(), c.document.revision());
    if (!c.stipple.active()) return;
    c.optimizer.reset(c.document.scene().optimizer.seed);  // iteration 0, then the density's points
    c.optimizer.set_points(c.stipple.start_points());
    c.convergence.clear();
    c.has_loss = false;
}

Scene new_scene() {
    Scene s = make_preset("blue-noise");
    s.name = "untitled";
    return s;
}

void send_scene(StudioContext& c) {
    if (c.document.revision() == c.sent_revision) return;
    c.optimizer.set_scene(c.document.shared_scene(), c.document.revision());
    c.sent_revision = c.document.revision();
}

bool run_commands(StudioContext& c) {
    if (std::optional<ui::Command> chosen = c.file_dialogs.poll()) c.commands.push(*chosen);
    bool acted = !c.commands.empty();
    for (const ui::Command& command : c.commands.take()) {
        try {
            run(c, command, false);
        } catch (const std::exception& e) { c.error(e.what()); }
    }
    acted |= answer_file_request(c);
    send_scene(c);
    return acted;
}

void handle_dropped_file(StudioContext& c, const std::string& path) {
    const std::string ext = extension(path);
    if (ext == ".json")
        c.commands.push(ui::OpenScene{path});
    else if (is_image_path(path))
        c.commands.push(
            ui::OpenScene{path});  // a stippling of it (the target editor sets a class's image)
    else if (ext == ".txt" || ext == ".csv" || ext == ".npy" || ext == ".bin")
        c.commands.push(ui::LoadPoints{path});
    else
        c.error("dropped '" + path + "': not a scene (.json), an image or a point file");
}

}  // namespace fsot::studio
