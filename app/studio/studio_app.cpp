#include "app/studio/studio_app.h"

#include <imgui.h>
#include <imgui_internal.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

#if FSOT_HAVE_EGL
#include "app/studio/egl_offscreen_window.h"
#endif
#include "app/studio/framebuffer_pixels.h"
#include "app/studio/glfw_window.h"
#include "app/studio/image_scene.h"
#include "app/studio/run_commands.h"
#include "app/studio/shortcuts.h"
#include "app/studio/studio_ui.h"
#include "app/studio/test_layout.h"
#include "app/studio/thread_cpu.h"
#include "core/error.h"
#include "core/error_tile_scene.h"
#include "core/image.h"
#include "core/presets.h"
#include "core/scene_json.h"
#include "ui/gl.h"

namespace fsot::studio {
namespace {

// Frames drawn after input before the loop may idle (a click shows over two or three), and
// the longest wait of an idle loop (it then draws one frame: the layout file, the clock).
constexpr int kBusyFrames = 6;
constexpr double kIdleWaitSeconds = 0.5;

// The 1-minute load average ("-1" where /proc/loadavg cannot be read): benchmark numbers on
// a shared machine are read with it.
double load_average() {
    std::ifstream in("/proc/loadavg");
    double one = -1;
    in >> one;
    return one;
}

double clock_seconds() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

// --spectrum all | class:T | subclass:T:Z
SubsetSpec parse_subset(const std::string& text, const Scene& scene) {
    SubsetSpec s;
    if (text == "all") return s;
    auto fail = [&] {
        throw Error("--spectrum '" + text + "': expected all, class:T or subclass:T:Z");
    };
    auto colon = text.find(':');
    if (colon == std::string::npos) fail();
    std::string kind = text.substr(0, colon), rest = text.substr(colon + 1);
    s.kind = SubsetSpec::Kind::Subclass;
    try {
        auto second = rest.find(':');
        s.class_index = std::stoi(rest.substr(0, second));
        if (kind == "subclass" && second != std::string::npos)
            s.threshold = std::stod(rest.substr(second + 1));
        else if (kind != "class")
            fail();
    } catch (const std::logic_error&) { fail(); }
    if (s.class_index < 0 || s.class_index >= int(scene.classes.size()))
        throw Error("--spectrum '" + text + "': the scene has no class " +
                    std::to_string(s.class_index));
    return s;
}

std::unique_ptr<Window> make_window(const StudioOptions& o) {
    if (!o.offscreen) return std::make_unique<GlfwWindow>(o.width, o.height, "fsot-studio");
#if FSOT_HAVE_EGL
    return std::make_unique<EglOffscreenWindow>(o.width, o.height);
#else
    throw Error("--offscreen: this build has no EGL");
#endif
}

// Interactive runs open the window at the size it had when the studio last closed.
StudioOptions with_remembered_size(StudioOptions o) {
    if (o.headless() || o.size_given) return o;
    std::string problem;
    const StudioSettings s = load_settings(default_settings_path(), &problem);
    if (s.window_width >= 640 && s.window_height >= 480) {
        o.width = s.window_width;
        o.height = s.window_height;
    }
    return o;
}

}  // namespace

Scene initial_scene(const StudioOptions& o, std::string* path, std::string* error) {
    Scene scene;
    path->clear();
    try {
        if (!o.scene_path.empty()) {
            scene = load_scene(o.scene_path);
            *path = o.scene_path;
        } else if (!o.image_path.empty()) {
            scene = stipple_scene_for_image(o.image_path, o.points > 0 ? std::size_t(o.points) : 0)
                        .scene;
        } else {
            scene = make_preset(o.preset.empty() ? default_preset_name() : o.preset);
        }
    } catch (const Error& e) {
        *error = e.what();
        scene = make_preset(default_preset_name());
        path->clear();
    }
    try {
        if (!o.backend.empty()) scene.optimizer.backend = backend_from_string(o.backend);
        if (o.points > 0) {
            if (scene.points.coordinate == ClassCoordinate::Pixel)
                throw Error("--points: a pixel scene's count is tile * tile * spp");
            scene.points.count = std::size_t(o.points);
        }
        scene.validate();
    } catch (const Error& e) { *error += (error->empty() ? "" : "; ") + std::string(e.what()); }
    return scene;
}

StudioApp::StudioApp(const StudioOptions& options)
    : options_(with_remembered_size(options)), window_(make_window(options_)) {
    window_->ignore_mouse(options_.headless());
    std::string path, error;
    Scene scene = initial_scene(options_, &path, &error);
    context_ = std::make_unique<StudioContext>(options_, scene, path);
    StudioContext& c = *context_;
    if (!error.empty()) c.error(error);
    if (!options_.spectra.empty()) {
        c.ui.spectra.sections.clear();
        for (const std::string& s : options_.spectra) {
            try {
                ui::SpectrumSection section;
                section.id = c.ui.spectra.next_id++;
                section.subset = parse_subset(s, c.document.scene());
                c.ui.spectra.sections.push_back(section);
            } catch (const Error& e) { c.error(e.what()); }
        }
    }
    c.note(ui::Notice::Level::Info, "OpenGL renderer: " + window_->renderer_name());
    // The loop idles when nothing moves; a finished spectrum or loss wakes it.
    Window* window = window_.get();
    c.spectra.on_publish([window] { window->wake(); });
    c.loss.on_publish([window] { window->wake(); });
    c.optimizer.on_publish([window] { window->wake(); });
    send_scene(c);
    start_points(c);
    if (std::string e = c.stipple.take_error(); !e.empty()) c.error(e);
    if (!options_.paused) c.optimizer.play();
}

void StudioApp::frame() {
    StudioContext& c = *context_;
    const double start = clock_seconds();
    const double interval = last_frame_start_ > 0 ? start - last_frame_start_ : 0;
    last_frame_start_ = start;

    const bool breakdown = options_.bench_frames > 0;
    double mark = start;
    // Benchmark only: finish GL work and charge the time since the last mark to `part`.
    auto lap = [&](FrameStats::Part part, bool gl) {
        if (!breakdown) return;
        if (gl) glFinish();
        double t = clock_seconds();
        c.frames.add_part(part, t - mark);
        mark = t;
    };

    // HiDPI and the View menu's UI scale: restyle between frames when either changed.
    if (const float scale = window_->content_scale() * c.ui.menu.ui_scale;
        std::abs(scale - window_->ui_scale()) > 0.01f) {
        window_->apply_ui_scale(scale);
        if (c.settings.ui_scale != c.ui.menu.ui_scale) {
            c.settings.ui_scale = c.ui.menu.ui_scale;
            c.save_settings();
        }
    }
    const double wait = idle_wait();
    window_->begin_frame(wait);
    // An early end of the wait is an event (input, a worker's result): draw a few frames, as
    // ImGui needs some to show what a click does (press, release, what it opened).
    const double woke_after = clock_seconds() - start;
    if (wait == 0 || woke_after < wait * 0.95) busy_frames_ = std::max(busy_frames_, 1);
    lap(FrameStats::Events, false);
    const std::vector<std::string> dropped = window_->take_dropped_paths();
    const std::vector<Window::KeyPress> presses = window_->take_key_presses();
    if (input_this_frame(!dropped.empty() || !presses.empty())) busy_frames_ = kBusyFrames;
    for (int b = 0; b < IM_ARRAYSIZE(ImGui::GetIO().MouseDown); ++b) {
        if (ImGui::GetIO().MouseClicked[b]) mouse_press_frame_ = frame_index_;
        if (ImGui::GetIO().MouseReleased[b]) mouse_release_frame_ = frame_index_;
    }
    for (const std::string& path : dropped) handle_dropped_file(c, path);
    for (const WorkerMessage& m : c.optimizer.take_messages())
        c.note(m.error ? ui::Notice::Level::Error : ui::Notice::Level::Info, m.text);

    // One way: scene -> optimizer -> points -> analysis -> views.
    auto snapshot = c.optimizer.latest();
    if (snapshot && snapshot != c.snapshot)
        c.convergence.add(snapshot->iteration, snapshot->optimize_seconds, snapshot->displacement);
    c.snapshot = snapshot;
    c.host_snapshot = c.optimizer.latest_with_host_points();
    const Scene& scene = c.document.scene();
    // Sections name classes by index: a class added or removed makes a fresh default set, as
    // does a scene that became an error tile or stopped being one (an undone New or Open).
    if (scene.classes.size() != c.sections_class_count ||
        is_error_tile(scene) != c.sections_error_tile) {
        if (c.sections_class_count != 0 && c.options.spectra.empty())
            ui::reset_sections(c.ui.spectra, scene);
        c.sections_class_count = scene.classes.size();
        c.sections_error_tile = is_error_tile(scene);
    }
    if (c.document.revision() != c.seen_revision) {
        // Spectra of a class's densest subclass follow its function as it is edited.
        ui::follow_thresholds(c.ui.spectra, scene);
        // A new point count or dimension starts from white noise: a new convergence log.
        if (c.seen_revision != 0 &&
            (scene.points.count != c.seen_count || scene.domain.dim != c.seen_dim)) {
            c.convergence.clear();
            c.has_loss = false;
            start_points(c);  // a stippling starts again from its density
        }
        c.stipple.follow(scene, c.document.revision());
        if (std::string e = c.stipple.take_error(); !e.empty()) c.error(e);
        c.seen_revision = c.document.revision();
        c.seen_count = scene.points.count;
        c.seen_dim = scene.domain.dim;
    }
    c.underlay.update(scene, ui::shown_class(c.ui.classes, scene));
    if (std::string e = c.underlay.take_error(); !e.empty()) c.error("target underlay: " + e);
    const bool paper = c.ui.points.paper && c.stipple.active();
    c.points_view.sync(c.snapshot.get(), scene, c.document.revision(), c.ui.points.filter,
                       paper ? c.stipple.drawing() : nullptr, c.stipple.version());
    if (std::string n = c.points_view.take_notice(); !n.empty()) c.note(ui::Notice::Level::Info, n);
    if (std::string e = c.points_view.take_error(); !e.empty()) {
        c.note(ui::Notice::Level::Warning, e);
        c.optimizer.set_device_positions(false);
    }
    c.spectrum_views.sync(c.spectra, c.ui.spectra.sections);
    for (const LossSample& l : c.loss.take_samples()) {
        c.convergence.add_loss(l.iteration, l.seconds, l.loss);
        c.last_loss = l;
        c.has_loss = true;
    }
    if (std::string e = c.loss.take_error(); !e.empty()) c.note(ui::Notice::Level::Warning, e);

    bool shown_running = c.optimizer.running();  // as the UI pass shows it
    draw_ui(c);
    handle_shortcuts(c, presses);
    if (window_->should_close()) {
        // The window's close button asks like Quit does when there are unsaved edits.
        window_->cancel_close();
        if (!c.pending) c.commands.push(ui::Quit{});
    }
    const std::uint64_t revision = c.document.revision();
    if (run_commands(c) && c.document.revision() == revision && !c.quit) {
        shown_running = c.optimizer.running();
        // The UI pass ran before the commands its clicks asked for: build it again, so that
        // this frame shows what a click did (Pause, a checkbox, a menu item, a dialog), not
        // the next. A scene edit waits for the next frame, whose syncs above (spectrum
        // sections, colours, the stippling) follow the new scene before any panel draws it.
        rebuild_ui();
        run_commands(c);  // what the second pass asked for, if anything; no third pass
    }
    if (shown_running != shown_running_) {
        shown_running_ = shown_running;
        shown_since_frame_ = frame_index_;
    }
    const bool popup_open =
        ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId | ImGuiPopupFlags_AnyPopupLevel);
    const bool typing = ImGui::GetIO().WantTextInput;
    const ImGuiWindow* modal = ImGui::GetTopMostPopupModal();
    const std::string modal_open = modal ? modal->Name : "";

    c.spectra.set_interval(c.ui.spectra.refresh_seconds);
    const std::vector<SpectrumJob> jobs = SpectrumViews::jobs(c.ui.spectra);
    c.spectra.update(jobs, c.host_snapshot, c.document.shared_scene(), c.document.revision());
    // The loss is defined for index-coordinate classes (core/analysis/scene_loss.h).
    const bool measures_loss = c.document.scene().points.coordinate == ClassCoordinate::Index;
    if (measures_loss)
        c.loss.update(c.host_snapshot, c.document.shared_scene(), c.document.revision());
    c.optimizer.set_host_readers(!jobs.empty() || measures_loss);
    c.optimizer.set_stop_at(
        c.ui.run.stop_at_target ? std::uint64_t(std::max(0, scene.optimizer.iterations)) : 0);
    c.optimizer.request_batch();
    lap(FrameStats::BuildUi, false);

    c.points_view.prepare(&c.ui.points, c.underlay.texture(), c.underlay.version());
    window_->render_ui();  // the points are drawn within, from the points panel's callback
    lap(FrameStats::DrawUi, true);
    if (!c.screenshot_request.empty()) take_screenshot(std::exchange(c.screenshot_request, {}));
    if (!options_.test_layout.empty()) {
        try {
            TestLayoutState state;
            state.scene = c.document.scene().name;
            state.undo_depth = c.document.undo_depth();
            state.modified = c.document.modified();
            state.running = c.optimizer.running();
            state.shown_running = shown_running;
            state.shown_since_frame = shown_since_frame_;
            state.mouse_press_frame = mouse_press_frame_;
            state.mouse_release_frame = mouse_release_frame_;
            state.frame_start = start;
            state.selected_class = ui::shown_class(c.ui.classes, c.document.scene());
            state.typing = typing;
            state.popup = popup_open;
            state.modal = modal_open;
            write_test_layout(options_.test_layout, c.probe, *window_, frame_index_, state);
        } catch (const Error& e) { c.error(e.what()); }
    }
    window_->swap();
    lap(FrameStats::Swap, true);
    ++frame_index_;
    if (busy_frames_ > 0) --busy_frames_;

    const double work = clock_seconds() - start;
    c.frames.add(work, interval, options_.bench_frames > 0);
    // Pacing: no vertical sync under Xvfb, and spinning would take CPU from the optimizer.
    if (options_.max_fps > 0) {
        double left = 1.0 / options_.max_fps - work;
        if (left > 0) std::this_thread::sleep_for(std::chrono::duration<double>(left));
    }
}

void StudioApp::rebuild_ui() {
    // A new ImGui frame on the same input: presses, releases, typed characters and mouse
    // motion were consumed by the first pass (ImGui registers them on the frame they change),
    // so no click acts twice; only what the commands changed is drawn anew.
    ImGui::EndFrame();
    ImGui::GetIO().DeltaTime = 1e-6f;  // NewFrame needs time to pass; no timer may fire
    ImGui::NewFrame();
    draw_ui(*context_);
}

double StudioApp::idle_wait() const {
    const StudioContext& c = *context_;
    if (options_.headless() || busy_frames_ > 0 || c.optimizer.running() || !c.commands.empty())
        return 0;
    // A native file dialog is polled; otherwise the workers wake the loop with their results.
    return c.file_dialogs.waiting() || c.underlay.loading() ? 0.05 : kIdleWaitSeconds;
}

bool StudioApp::input_this_frame(bool keys_or_drops) const {
    const ImGuiIO& io = ImGui::GetIO();
    if (keys_or_drops || io.MouseDelta.x != 0 || io.MouseDelta.y != 0 || io.MouseWheel != 0 ||
        io.MouseWheelH != 0 || io.InputQueueCharacters.Size > 0)
        return true;
    for (int b = 0; b < IM_ARRAYSIZE(io.MouseDown); ++b)
        if (io.MouseDown[b] || io.MouseReleased[b]) return true;
    return false;
}

void StudioApp::take_screenshot(const std::string& path) {
    try {
        const int w = window_->framebuffer_width(), h = window_->framebuffer_height();
        const std::filesystem::path folder = std::filesystem::path(path).parent_path();
        std::error_code ec;  // a folder that cannot be made fails the write, which says so
        if (!folder.empty()) std::filesystem::create_directories(folder, ec);
        write_image_8bit(path, w, h, 4, read_framebuffer_rgba(w, h, window_->framebuffer()));
        context_->note(ui::Notice::Level::Info, "saved a screenshot to " + path);
    } catch (const Error& e) { context_->error(e.what()); }
}

void StudioApp::run_headless() {
    StudioContext& c = *context_;
    // Each frame gets its whole batch, so that N frames mean the same work on any machine.
    for (int i = 0; i < options_.frames && !c.quit; ++i) {
        frame();
        c.optimizer.wait_idle();
    }
    c.optimizer.pause();
    c.optimizer.wait_idle();
    frame();  // shows the last points and asks for their spectra
    if (!c.spectra.wait_current(120.0)) c.error("spectra did not finish within 120 s");
    c.loss.wait_current(60.0);
    if (!options_.screenshot.empty()) c.screenshot_request = options_.screenshot;
    frame();  // draws the finished spectra (and takes the screenshot)
}

void StudioApp::run_benchmark() {
    StudioContext& c = *context_;
    constexpr int kWarmup = 30;
    for (int i = 0; i < kWarmup; ++i) frame();
    c.frames = FrameStats{};
    auto first = c.optimizer.latest();
    const std::uint64_t it0 = first ? first->iteration : 0;
    const std::uint64_t spectra0 = c.spectra.results_published();
    const double load0 = load_average();
    const ThreadTimesByName threads0 = thread_times();
    const double t0 = clock_seconds();
    for (int i = 0; i < options_.bench_frames && !c.quit; ++i) frame();
    const double seconds = clock_seconds() - t0;
    const ThreadTimesByName threads = thread_times_between(threads0, thread_times());
    auto last = c.optimizer.latest();
    const std::uint64_t iterations = (last ? last->iteration : 0) - it0;
    const std::size_t panels = SpectrumViews::jobs(c.ui.spectra).size();
    const double spectra_per_second = double(c.spectra.results_published() - spectra0) / seconds;

    FrameStats::Summary s = c.frames.summary();
    nlohmann::json j;
    j["renderer"] = window_->renderer_name();
    j["backend"] = c.optimizer.status().description;
    j["scene"] = c.document.scene().name;
    j["points"] = c.document.scene().points.count;
    j["window"] = {options_.width, options_.height};
    j["frames"] = s.frames;
    j["frame_ms"] = {{"mean", s.mean_ms}, {"p50", s.p50_ms}, {"p95", s.p95_ms}, {"max", s.max_ms}};
    j["frames_per_second"] = s.fps;
    for (int p = 0; p < FrameStats::PartCount; ++p)
        j["frame_parts_ms"][FrameStats::part_name(FrameStats::Part(p))] =
            c.frames.part_mean_ms(FrameStats::Part(p));
    j["budget_ms"] = c.optimizer.budget_ms();
    j["optimizer_iterations_per_second"] = double(iterations) / seconds;
    j["spectrum_panels"] = panels;
    j["spectrum_refreshes_per_second_per_panel"] =
        panels ? spectra_per_second / double(panels) : 0.0;
    // CPU per frame by thread: what a frame costs whatever the machine's load; the wait is
    // time ready to run without a free core (the load's share).
    j["load_average"] = {load0, load_average()};
    const double per_frame_ms = s.frames ? 1000.0 / double(s.frames) : 0.0;
    j["cpu_ms_per_frame"] = nlohmann::json::object();
    j["cpu_wait_ms_per_frame"] = nlohmann::json::object();
    for (const auto& [name, t] : threads) {
        j["cpu_ms_per_frame"][name] = t.run * per_frame_ms;
        j["cpu_wait_ms_per_frame"][name] = t.wait * per_frame_ms;
    }
    std::printf("%s\n", j.dump(2).c_str());
    if (!options_.bench_out.empty()) {
        std::ofstream out(options_.bench_out);
        out << j.dump(2) << "\n";
        if (!out) c.error("cannot write " + options_.bench_out);
    }
}

int StudioApp::run() {
    if (options_.bench_frames > 0)
        run_benchmark();
    else if (options_.frames > 0)
        run_headless();
    else
        while (!context_->quit) frame();
    if (window_) {
        int x = 0, y = 0, w = 0, h = 0;
        window_->client_rect(&x, &y, &w, &h);
        context_->settings.window_width = w;
        context_->settings.window_height = h;
    }
    context_->save_settings();
    return 0;
}

}  // namespace fsot::studio
