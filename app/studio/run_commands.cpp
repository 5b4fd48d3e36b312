#include "app/studio/run_commands.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <random>

#include "app/studio/png_file.h"
#include "app/studio/spectrum_image.h"
#include "core/error.h"
#include "core/image.h"
#include "core/point_io.h"
#include "core/presets.h"
#include "core/scene_json.h"

namespace fsot::studio {
namespace {

namespace fs = std::filesystem;

std::string extension(const std::string& path) {
    std::string ext = fs::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    return ext;
}

void make_parent(const std::string& path) {
    fs::path parent = fs::path(path).parent_path();
    std::error_code ec;
    if (!parent.empty()) fs::create_directories(parent, ec);
}

// A new document (file or preset): fresh spectra sections, the first class selected.
void adopt(StudioContext& c, const Scene& scene, const std::string& what, const std::string& path) {
    c.document.replace(scene, what, path);
    ui::reset_sections(c.ui.spectra, c.document.scene());
    c.ui.classes = ui::ClassPanelState{};
    c.ui.points.filter = ui::PointFilter{};
    c.ui.points.camera = ui::PointViewCamera{};
    send_scene(c);
}

void transport(StudioContext& c, ui::TransportAction action) {
    switch (action) {
        case ui::TransportAction::Play:
            c.optimizer.play();
            break;
        case ui::TransportAction::Pause:
            c.optimizer.pause();
            break;
        case ui::TransportAction::TogglePlay:
            if (c.optimizer.running())
                c.optimizer.pause();
            else
                c.optimizer.play();
            break;
        case ui::TransportAction::Step:
            c.optimizer.step(1);
            break;
        case ui::TransportAction::Reset:
            send_scene(c);
            c.optimizer.reset(c.document.scene().optimizer.seed);
            c.convergence.clear();
            c.has_loss = false;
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
            c.note(ui::Notice::Level::Info, "new seed " + std::to_string(edited.optimizer.seed));
            break;
        }
    }
}

void save(StudioContext& c, const std::string& requested) {
    std::string path = !requested.empty()           ? requested
                       : !c.document.path().empty() ? c.document.path()
                                                    : c.options.save_path;
    make_parent(path);
    c.document.save(path);
    c.note(ui::Notice::Level::Info, "saved the scene to " + path);
}

void export_points(StudioContext& c, const std::string& path) {
    if (!c.snapshot) throw Error("no points to export yet");
    point_format_from_path(path);  // refuses an unknown extension before touching the disk
    make_parent(path);
    write_points(path, c.snapshot->points, c.document.scene());
    c.note(ui::Notice::Level::Info,
           "exported " + std::to_string(c.snapshot->points.size()) + " points to " + path);
}

void export_spectrum(StudioContext& c, int id, const std::string& path) {
    auto result = c.spectrum_views.result(id);
    if (!result || !result->error.empty()) throw Error("this spectrum has no result to export yet");
    const std::string ext = extension(path);
    make_parent(path);
    if (ext == ".png")
        write_png_rgba(path, result->width, result->width, result->rgba);
    else if (ext == ".csv")
        write_radial_csv(path, result->radial);
    else
        throw Error("spectrum export '" + path + "': use .png (image) or .csv (radial average)");
    c.note(ui::Notice::Level::Info, "exported the spectrum to " + path);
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
    c.note(ui::Notice::Level::Info, "class '" + scene.classes[t].name + "' follows " + path);
}

void run(StudioContext& c, const ui::Command& command) {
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
            else if constexpr (std::is_same_v<T, ui::LoadPreset>)
                adopt(c, make_preset(cmd.name), "preset " + cmd.name, "");
            else if constexpr (std::is_same_v<T, ui::OpenScene>)
                adopt(c, load_scene(cmd.path), "open " + cmd.path, cmd.path);
            else if constexpr (std::is_same_v<T, ui::SaveScene>)
                save(c, cmd.path);
            else if constexpr (std::is_same_v<T, ui::ExportPoints>)
                export_points(c, cmd.path);
            else if constexpr (std::is_same_v<T, ui::ExportSpectrum>)
                export_spectrum(c, cmd.panel_id, cmd.path);
            else if constexpr (std::is_same_v<T, ui::SaveScreenshot>)
                c.screenshot_request = cmd.path;
            else if constexpr (std::is_same_v<T, ui::SetTargetImage>)
                set_target_image(c, cmd.class_index, cmd.path);
            else if constexpr (std::is_same_v<T, ui::Quit>)
                c.quit = true;
        },
        command);
}

}  // namespace

void send_scene(StudioContext& c) {
    if (c.document.revision() == c.sent_revision) return;
    c.optimizer.set_scene(c.document.shared_scene(), c.document.revision());
    c.sent_revision = c.document.revision();
}

void run_commands(StudioContext& c) {
    for (const ui::Command& command : c.commands.take()) {
        try {
            run(c, command);
        } catch (const std::exception& e) {
            c.error(e.what());
        }
    }
    send_scene(c);
}

void handle_dropped_file(StudioContext& c, const std::string& path) {
    const std::string ext = extension(path);
    if (ext == ".json") {
        c.commands.push(ui::OpenScene{path});
        return;
    }
    static const char* const kImages[] = {".png", ".jpg", ".jpeg", ".exr", ".tif", ".tiff",
                                          ".pgm", ".ppm", ".pfm",  ".bmp", ".hdr"};
    for (const char* e : kImages)
        if (ext == e) {
            c.commands.push(ui::SetTargetImage{c.ui.classes.selected, path});
            return;
        }
    c.error("dropped '" + path + "': not a scene (.json) or an image");
}

}  // namespace fsot::studio
