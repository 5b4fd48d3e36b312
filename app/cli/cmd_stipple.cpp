// `fsot stipple IMAGE -o OUT`: a stippling scene generated from the image (core/stipple_scene.h),
// optimised, and written as drawings (.png, .svg, .pdf) and/or point files.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <thread>
#include <vector>

#include "app/backend/backend.h"
#include "app/cli/commands.h"
#include "app/cli/progress.h"
#include "app/render/stipple_drawing.h"
#include "core/analysis/scene_loss.h"
#include "core/analysis/sliced_wasserstein.h"
#include "core/analysis/subset.h"
#include "core/analysis/tone_reading.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/image.h"
#include "core/image_on_paper.h"
#include "core/point_io.h"
#include "core/scene_json.h"
#include "core/stipple_bound.h"
#include "core/stipple_scene.h"
#include "core/thread_pool.h"

namespace fsot::cli {
namespace {

struct StippleOptions {
    std::string start = "density";
    std::string image, colors = "mono", levels = "auto", gamma, dot_size = "1", density_out,
                       scene_out, order_weights, backend;
    std::vector<std::string> outputs;
    long long points = 4096;
    std::optional<long long> iterations, projections, seed, threads;
    std::optional<double> step_size;
    int png_size = 2400;
    bool report = false, quiet = false;
};

double parse_double(const std::string& text, const std::string& flag) {
    try {
        std::size_t used = 0;
        const double v = std::stod(text, &used);
        if (used == text.size() && std::isfinite(v)) return v;
    } catch (const std::exception&) {}
    throw Error(flag + ": '" + text + "' is not a number");
}

Levels parse_levels(const std::string& text) {
    if (text == "auto") return Levels::automatic();
    if (text == "none") return Levels::none();
    const auto colon = text.find(':');
    if (colon == std::string::npos)
        throw Error("--levels: '" + text + "' must be auto, none or LO:HI");
    const double lo = parse_double(text.substr(0, colon), "--levels"),
                 hi = parse_double(text.substr(colon + 1), "--levels");
    if (!(lo >= 0 && lo < hi))
        throw Error(
            "--levels: LO:HI needs 0 <= LO < HI (HI may be above 1 for a high dynamic "
            "range image)");
    return Levels::fixed(lo, hi);
}

std::vector<double> parse_weights(const std::string& text) {
    std::vector<double> w;
    std::size_t start = 0;
    while (start <= text.size()) {
        const std::size_t comma = std::min(text.find(',', start), text.size());
        const double v = parse_double(text.substr(start, comma - start), "--order-weights");
        if (!(v >= 0)) throw Error("--order-weights: weights must be >= 0");
        w.push_back(v);
        start = comma + 1;
    }
    return w;
}

long long in_range(const char* flag, long long v, long long lo, long long hi) {
    if (v < lo || v > hi)
        throw Error(std::string(flag) + ": " + std::to_string(v) + " is out of range (" +
                    std::to_string(lo) + " to " + std::to_string(hi) + ")");
    return v;
}

StippleSettings settings_of(const StippleOptions& o) {
    StippleSettings s;
    s.image = o.image;
    try {
        s.colours = parse_stipple_colours(o.colors);
    } catch (const Error& e) { throw Error(std::string("--colors: ") + e.what()); }
    s.points = static_cast<std::size_t>(in_range("--points", o.points, 1, 1ll << 31));
    s.levels = parse_levels(o.levels);
    // auto gamma by default for one channel only: a gamma per ink would shift the hues
    const std::string gamma =
        o.gamma.empty() ? (s.colours.channels.size() == 1 ? "auto" : "1") : o.gamma;
    s.auto_gamma = gamma == "auto";
    if (!s.auto_gamma) {
        s.gamma = parse_double(gamma, "--gamma");
        if (!(s.gamma > 0)) throw Error("--gamma: must be > 0 (or auto)");
    }
    if (!o.order_weights.empty()) s.order_weights = parse_weights(o.order_weights);
    return s;
}

void apply_overrides(const StippleOptions& o, Scene& s) {
    if (o.iterations)
        s.optimizer.iterations =
            static_cast<int>(in_range("--iterations", *o.iterations, 0, 1 << 30));
    if (o.projections)
        s.optimizer.projections =
            static_cast<int>(in_range("--projections", *o.projections, 1, 1 << 20));
    if (o.seed)
        s.optimizer.seed = static_cast<std::uint64_t>(in_range("--seed", *o.seed, 0, 1ll << 62));
    if (o.threads)
        s.optimizer.threads = static_cast<int>(in_range("--threads", *o.threads, 0, 1024));
    if (o.step_size) {
        if (!(*o.step_size > 0)) throw Error("--step-size: must be > 0");
        s.optimizer.step_size = *o.step_size;
    }
    if (!o.backend.empty()) {
        try {
            s.optimizer.backend = backend_from_string(o.backend);
        } catch (const Error& e) { throw Error(std::string("--backend: ") + e.what()); }
    }
    s.validate();
}

// --dot-size: a multiple of the adaptive size, or millimetres on the 180 mm page.
struct DotSize {
    double scale = 1, mm = 0;
};
DotSize parse_dot_size(const std::string& text) {
    DotSize d;
    if (text.size() > 2 && text.substr(text.size() - 2) == "mm") {
        d.mm = parse_double(text.substr(0, text.size() - 2), "--dot-size");
        if (!(d.mm > 0)) throw Error("--dot-size: must be > 0");
    } else {
        d.scale = parse_double(text, "--dot-size");
        if (!(d.scale > 0)) throw Error("--dot-size: must be > 0");
    }
    return d;
}

// The files --density-out writes: FILE for one channel, FILE-NAME.ext for several.
std::vector<std::string> density_files(const StippleScene& st, const std::string& path) {
    const auto& channels = st.colours.channels;
    if (channels.size() == 1) return {path};
    std::vector<std::string> files;
    const auto dot = path.find_last_of('.');
    for (const auto& c : channels)
        files.push_back(path.substr(0, dot) + "-" + c.name + path.substr(dot));
    return files;
}

// Every output file with its flag, for the checks before the work.
std::vector<std::pair<std::string, std::string>> named_outputs(const StippleOptions& o) {
    std::vector<std::pair<std::string, std::string>> all;
    for (const auto& out : o.outputs) all.emplace_back("-o", out);
    if (!o.scene_out.empty()) all.emplace_back("--scene-out", o.scene_out);
    if (!o.density_out.empty()) all.emplace_back("--density-out", o.density_out);
    return all;
}

// Each file can be written (its folder exists and takes files: the system's reason if not), none
// is the image, and no two are one file.
void check_writable(const std::vector<std::pair<std::string, std::string>>& files,
                    const std::string& image) {
    for (std::size_t i = 0; i < files.size(); ++i) {
        const auto& [flag, path] = files[i];
        check_output_path(path, flag);
        if (same_output_file(path, image))
            throw Error(flag + " " + path + ": is the image being stippled");
        for (std::size_t j = 0; j < i; ++j)
            if (same_output_file(path, files[j].second))
                throw Error(files[j].first + " " + files[j].second + " and " + flag + " " + path +
                            " name the same file");
    }
}

// Every output is checked before the work: a bad extension, a missing cairo, a folder that is
// missing or takes no files, an option that does not parse fail at once.
void check_outputs(const StippleOptions& o) {
    if (o.outputs.empty())
        throw Error("-o: give at least one output (.png, .svg, .pdf, .txt, .csv, .npy)");
    for (const auto& out : o.outputs) {
        if (is_render_path(out)) {
            if (!can_render_stipples() && out.substr(out.size() - 4) != ".svg")
                throw Error(
                    "-o " + out +
                    ": this build has no cairo to draw PNG or PDF with (install libcairo2-dev "
                    "and reconfigure), or write .svg or a point file (.txt, .csv, .npy)");
        } else {
            try {
                point_format_from_path(out);
            } catch (const Error& e) {
                throw Error(std::string("-o: ") + e.what() + "; drawings: .png, .svg, .pdf");
            }
        }
    }
    if (!o.density_out.empty()) {
        const auto dot = o.density_out.find_last_of('.');
        const std::string e = dot == std::string::npos ? "" : o.density_out.substr(dot);
        if (e != ".pfm" && e != ".exr" && e != ".png")
            throw Error("--density-out: '" + o.density_out + "' must end in .pfm, .exr or .png");
    }
    parse_dot_size(o.dot_size);
    if (o.start != "density" && o.start != "noise")
        throw Error("--start: '" + o.start + "' must be density or noise");
    check_writable(named_outputs(o), o.image);
}

// The image path as the scene file at `scene_path` must hold it (relative to its folder).
std::string image_path_for(const std::string& image, const std::string& scene_path) {
    namespace fs = std::filesystem;
    const fs::path folder = fs::absolute(scene_path).parent_path();
    return fs::relative(fs::absolute(image), folder).generic_string();
}

// SW2 x sqrt(m) of every class to its target; the classes measured in parallel (each sorts its
// 65536 or more target draws on every direction, by radix: 3.7 s of CPU for CMYK's 15 classes).
std::vector<double> class_accuracies(const Scene& scene, const PointSet& points) {
    const int classes = int(scene.classes.size());
    const int threads = scene.optimizer.threads > 0
                            ? scene.optimizer.threads
                            : int(std::max(1u, std::thread::hardware_concurrency()));
    // the targets (their images read, their draws made) on this thread, the distances on all
    std::vector<PointSet> subsets;
    std::vector<ProjectedTarget> targets;
    DensityImageCache inks;  // each ink's image read once, not once per class that holds it
    for (int t = 0; t < classes; ++t) {
        subsets.push_back(
            gather(points, select_subset(scene, SubsetSpec::subclass(scene, t, 0.0))));
        targets.push_back(class_target(
            scene, t, std::max<std::size_t>(1 << 16, 16 * subsets.back().size()), &inks));
    }
    std::vector<double> accuracy(classes);
    ThreadPool pool(std::min(threads, classes));
    pool.run([&](int thread) {
        for (int t = thread; t < classes; t += pool.size())
            accuracy[t] = std::sqrt(sliced_wasserstein_squared(subsets[t], targets[t]) *
                                    double(subsets[t].size()));
    });
    return accuracy;
}

// An ink whose m points cannot reach the goal (core/stipple_bound.h) shows the bound with it.
void print_report(const StippleScene& st, const Scene& scene, const PointSet& points) {
    std::fprintf(stderr,
                 "sliced W2 x sqrt(m) to each class's target (%.2f: the goal; independent draws: "
                 "about 0.4):\n",
                 kStippleAccuracyGoal);
    const std::vector<double> accuracy = class_accuracies(scene, points);
    for (int t = 0; t < int(scene.classes.size()); ++t) {
        const std::size_t m = select_subset(scene, SubsetSpec::subclass(scene, t, 0.0)).size();
        const int channel = st.channel_of_class[t];
        const double bound = channel >= 0 ? st.sw2_bound[channel] : 0.0;
        std::fprintf(stderr, "  %-12s m = %6zu  %.4f", scene.classes[t].name.c_str(), m,
                     accuracy[t]);
        if (bound > kStippleAccuracyGoal)
            std::fprintf(stderr, "  (no set of %zu point%s can go below %.4f)", m,
                         m == 1 ? "" : "s", bound);
        std::fprintf(stderr, "\n");
    }
}

void stipple(const StippleOptions& o) {
    check_outputs(o);
    StippleSettings settings = settings_of(o);
    const StippleScene st = make_stipple_scene(settings);
    Scene scene = st.scene;
    apply_overrides(o, scene);
    if (!o.quiet)
        for (const auto& n : st.notices) std::fprintf(stderr, "%s\n", n.c_str());
    // with several channels, the density files are known now: checked before the work too
    const std::vector<std::string> densities =
        o.density_out.empty() ? std::vector<std::string>{} : density_files(st, o.density_out);
    if (densities.size() > 1) {
        auto files = named_outputs(o);
        files.pop_back();
        for (const auto& f : densities) files.emplace_back("--density-out", f);
        check_writable(files, o.image);
    }

    std::string notice;
    auto optimizer = make_optimizer(scene, &notice);
    if (!o.quiet) std::fprintf(stderr, "%s\n", notice.c_str());
    if (o.start == "density") optimizer->set_points(initial_stipple_points(st));
    const int total = scene.optimizer.iterations;
    ProgressBar bar(static_cast<std::uint64_t>(total));
    const std::clock_t cpu_start = std::clock();
    const auto start = std::chrono::steady_clock::now();
    for (int done = 0; done < total;) {
        const int now = std::min(16, total - done);
        optimizer->step(now);
        done += now;
        bar.update(static_cast<std::uint64_t>(done));
    }
    bar.finish();
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double cpu = double(std::clock() - cpu_start) / CLOCKS_PER_SEC;
    const PointSet points = optimizer->points();

    const DotSize dot = parse_dot_size(o.dot_size);
    const StippleDrawing drawing = make_stipple_drawing(st, points, dot.scale, dot.mm);
    // Every output is written to a temporary name beside it, then all are renamed into place: a
    // failure (or a signal) leaves none of them, not some.
    std::vector<std::unique_ptr<StagedPath>> staged;
    auto stage = [&](const std::string& path,
                     const std::function<void(const std::string&)>& write) {
        staged.push_back(std::make_unique<StagedPath>(path));
        try {
            write(staged.back()->temp());
        } catch (const Error& e) { throw Error(staged.back()->named(e.what())); }
    };
    for (const auto& out : o.outputs)
        stage(out, [&](const std::string& temp) {
            if (is_render_path(out))
                render_stipples(temp, drawing, points, o.png_size);
            else
                write_points(temp, points, scene);
        });
    for (std::size_t k = 0; k < densities.size(); ++k)
        stage(densities[k], [&](const std::string& temp) {
            const ToneDensity& t = st.tones[k];
            std::vector<float> v(t.values.begin(), t.values.end());
            write_image_float(temp, t.width, t.height, 1, v);
        });
    if (!o.scene_out.empty())
        stage(o.scene_out, [&](const std::string& temp) {
            Scene saved = scene;
            for (auto& c : saved.classes) {
                auto fix = [&](TargetSpec& t, auto& self) -> void {
                    if (t.kind == TargetKind::Image) t.path = image_path_for(o.image, o.scene_out);
                    for (auto& comp : t.components) self(comp.target, self);
                };
                fix(c.target, fix);
            }
            save_scene(saved, temp);
        });
    for (auto& f : staged) f->commit();
    if (o.quiet) return;
    std::fprintf(stderr,
                 "%s: %zu points, %zu classes, %d iterations x %d projections in %.2f s (%.2f s of "
                 "CPU, %s)\n",
                 scene.name.c_str(), points.size(), scene.classes.size(), total,
                 scene.optimizer.projections, seconds, cpu, optimizer->description().c_str());
    std::fprintf(stderr, "dots %.3g of the image's long side (%.2f mm on a 180 mm page)\n",
                 drawing.dot_diameter / std::max(drawing.extent_x, drawing.extent_y),
                 180 * drawing.dot_diameter / std::max(drawing.extent_x, drawing.extent_y));
    if (st.colours.channels.size() == 1) {
        // the image as it shows on the paper (its transparent areas are paper)
        const Image image = read_image(o.image);
        const ToneReading r =
            tone_reading(st.colours.paper == Paper::White ? on_white_paper(image) : image, points);
        std::fprintf(stderr, "reads: %s\n", r.describe().c_str());
    }
    if (o.report) print_report(st, scene, points);
}

}  // namespace

void add_stipple_command(CLI::App& app) {
    auto o = std::make_shared<StippleOptions>();
    auto* cmd = app.add_subcommand(
        "stipple", "Stipple an image (mono or colour) into a drawing or a point file");
    cmd->add_option("image", o->image,
                    "The image (PNG, JPEG, EXR, ... ; PGM/PPM/PFM without OpenImageIO)")
        ->required();
    cmd->add_option("-o,--output", o->outputs,
                    "Output: .png, .svg, .pdf (drawn) or .txt, .csv, .npy (points); repeatable")
        ->required();
    cmd->add_option("--colors", o->colors, "mono, cmyk, rgb or a list of channels (e.g. c,m,y,k)");
    cmd->add_option("--points", o->points, "Number of dots (default 4096)");
    cmd->add_option("--dot-size", o->dot_size,
                    "Dot diameter: a multiple of the adaptive size (default 1), or e.g. 0.4mm");
    cmd->add_option("--levels", o->levels,
                    "Black and white points: auto (1st/99th luminance percentiles), none or LO:HI");
    cmd->add_option("--gamma", o->gamma,
                    "Density exponent, or auto (default: auto for mono, 1 for colour)");
    cmd->add_option("--density-out", o->density_out,
                    "Write the density stippled (.pfm, .exr, 16-bit .png; one per channel)");
    cmd->add_option("--order-weights", o->order_weights,
                    "Class weights per union order: singles,pairs,triples,... (default 1)");
    cmd->add_option("--scene-out", o->scene_out, "Write the generated scene (JSON)");
    cmd->add_option("--png-size", o->png_size, "PNG: pixels per unit side (the image's long side)")
        ->check(CLI::Range(16, 32768));
    cmd->add_option("--iterations", o->iterations, "Override the iteration count");
    cmd->add_option("--projections", o->projections, "Override the projections per iteration");
    cmd->add_option("--step-size", o->step_size, "Override the step size");
    cmd->add_option("--seed", o->seed, "Override the seed");
    cmd->add_option("--threads", o->threads, "CPU threads (0 = all)");
    cmd->add_option("--backend", o->backend, "cpu, cuda or auto");
    cmd->add_option("--start", o->start,
                    "Start from the density (stratified draws, default) or white noise");
    cmd->add_flag("--report", o->report,
                  "Print the sliced W2 distance of every class to its target");
    cmd->add_flag("-q,--quiet", o->quiet, "Print nothing but errors");
    cmd->callback([o] { stipple(*o); });
}

}  // namespace fsot::cli
