#include <chrono>
#include <cstdio>
#include <memory>
#include <optional>
#include <sstream>

#include "app/backend/backend.h"
#include "app/cli/commands.h"
#include "app/cli/progress.h"
#include "app/cli/scene_options.h"
#include "app/render/scene_drawing.h"
#include "core/analysis/scene_loss.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/error_tile_scene.h"
#include "core/label_swapping_optimizer.h"
#include "core/point_io.h"
#include "core/tile_export.h"

namespace fsot::cli {
namespace {

struct RunOptions {
    SceneOptions scene;
    std::string output = "points.txt";
    std::string init;
    std::string log;                 // CSV of iteration, optimizer seconds, loss
    int log_every = 0;               // 0: 32 rows over the run
    std::string colour_by, size_by;  // drawings of placements; empty: by class, of equal size
    bool quiet = false;
};

// Appends (iteration, seconds, loss) rows: the scene's sliced W2 objective (eq. 7), so that a
// run's error can be plotted against its time. Evaluated outside the timed region.
class LossLog {
  public:
    LossLog(const Scene& scene, const std::string& path) : path_(path) {
        if (path.empty()) return;
        if (scene.points.coordinate == ClassCoordinate::Pixel)
            throw Error("--log: the sliced loss is computed for index-coordinate scenes only");
        std::vector<ProjectedTarget> targets;
        for (std::size_t t = 0; t < scene.classes.size(); ++t)
            targets.push_back(class_target(scene, static_cast<int>(t)));
        loss_ = std::make_unique<SceneLoss>(scene, targets);
        text_ << "iteration,seconds,loss\n";
    }
    bool enabled() const { return !path_.empty(); }
    void add(std::uint64_t iteration, double seconds, const PointSet& points) {
        char row[96];
        std::snprintf(row, sizeof row, "%llu,%.6f,%.9e\n",
                      static_cast<unsigned long long>(iteration), seconds, (*loss_)(points));
        text_ << row;
    }
    // Written to a temporary file, renamed into place only when the points are written too.
    std::unique_ptr<StagedFile> stage() const {
        if (!enabled()) return nullptr;
        return std::make_unique<StagedFile>(path_, [&](std::ostream& out) { out << text_.str(); });
    }

  private:
    std::string path_;
    std::unique_ptr<SceneLoss> loss_;  // the targets' side computed once for every row
    std::ostringstream text_;
};

template <class T>
T parse_flag(const char* flag, const std::string& text, T (*parse)(const std::string&)) {
    try {
        return parse(text);
    } catch (const Error& e) { throw Error(std::string(flag) + ": " + e.what()); }
}

// A drawing (.svg always; .png and .pdf with cairo) of an index-coordinate scene in 2D or more.
void check_drawing_output(const std::string& path, const Scene& scene) {
    if (is_error_tile(scene))
        throw Error("-o " + path +
                    ": drawings are of index-coordinate scenes (error tiles: .h, .tile, .exr)");
    if (scene.domain.dim < 2)
        throw Error("-o " + path + ": drawings need a scene of dimension 2 or more");
    std::string ext = path.substr(path.find_last_of('.'));
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (!can_render_stipples() && ext != ".svg")
        throw Error("-o " + path +
                    ": this build has no cairo to draw PNG or PDF with (install libcairo2-dev and "
                    "reconfigure), or write .svg");
}

void run(const RunOptions& opt) {
    Scene scene = opt.scene.resolve();
    // Every output is checked before the work, not after it (error tiles: also that the scene is
    // one).
    const std::optional<TileFormat> tile_format = tile_format_from_path(opt.output);
    if (tile_format) check_tile_output(opt.output, scene);
    const bool drawing = !tile_format && is_render_path(opt.output);
    PlacementStyle style;
    if (!opt.colour_by.empty())
        style.colour = parse_flag("--colour-by", opt.colour_by, placement_colour_from_string);
    if (!opt.size_by.empty())
        style.size = parse_flag("--size-by", opt.size_by, placement_size_from_string);
    std::optional<SceneDrawing> drawer;
    if (drawing) {
        check_drawing_output(opt.output, scene);
        drawer.emplace(scene, style);
        if (drawer->is_stippling() && style.colour)
            throw Error(
                "--colour-by: a stippling scene is drawn in its inks' colours (the option is for "
                "placements)");
        if (drawer->is_stippling() && style.size)
            throw Error(
                "--size-by: a stippling scene's dots are of one size (the option is for "
                "placements)");
    }
    const PointFormat format =
        tile_format || drawing ? PointFormat::Bin : point_format_from_path(opt.output);
    check_output_path(opt.output, "-o");
    if (!opt.log.empty()) {
        check_output_path(opt.log, "--log");
        if (same_output_file(opt.output, opt.log))
            throw Error("-o " + opt.output + " and --log " + opt.log + " name the same file");
    }
    std::string notice;
    auto optimizer = make_optimizer(scene, &notice);
    if (!opt.quiet) std::fprintf(stderr, "%s\n", notice.c_str());
    if (!opt.init.empty()) optimizer->set_points(read_points(opt.init, scene.domain.dim));

    const int total = scene.optimizer.iterations;
    LossLog log(scene, opt.log);
    const int log_every = opt.log_every > 0 ? opt.log_every : std::max(1, total / 32);
    ProgressBar bar(static_cast<std::uint64_t>(total));
    double seconds = 0;
    if (log.enabled()) log.add(0, 0.0, optimizer->points());
    const int chunk = log.enabled() ? log_every : 16;
    for (int done = 0; done < total;) {
        int now = std::min(chunk, total - done);
        auto start = std::chrono::steady_clock::now();
        optimizer->step(now);
        optimizer->finish();  // time finished work: the CUDA backend's step() only queues it
        seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        done += now;
        bar.update(static_cast<std::uint64_t>(done));
        if (log.enabled()) log.add(static_cast<std::uint64_t>(done), seconds, optimizer->points());
    }
    bar.finish();
    if (auto* swapping = dynamic_cast<const LabelSwappingOptimizer*>(optimizer.get());
        swapping && !opt.quiet) {
        const LabelSwapReport& r = swapping->last_swaps();
        std::fprintf(stderr,
                     "label swaps: %zu of %zu neighbour pairs in %d sweeps, the classes' "
                     "low-frequency power %.4g -> %.4g\n",
                     r.swaps, r.pairs, r.sweeps, r.power_before, r.power_after);
    }
    // Both outputs are staged, then renamed into place: a failure leaves neither behind.
    const PointSet points = optimizer->points();
    std::unique_ptr<StagedFile> log_file = log.stage();
    if (drawing) {
        // written atomically by the drawing code (cairo or the SVG writer), then the log
        render_stipples(opt.output, drawer->draw(points), points);
    } else {
        StagedFile points_file(
            opt.output,
            [&](std::ostream& out) {
                if (tile_format)
                    write_tile_to(out, *tile_format, points, scene, opt.output);
                else
                    write_points_to(out, format, points, scene);
            },
            tile_format ? *tile_format != TileFormat::Header
                        : format == PointFormat::Npy || format == PointFormat::Bin);
        points_file.commit();
    }
    if (log_file) log_file->commit();
    if (!opt.quiet)
        std::fprintf(stderr,
                     "%s: %zu points, %d iterations x %d projections in %.3f s (%s) -> %s\n",
                     scene.name.empty() ? "scene" : scene.name.c_str(), scene.points.count, total,
                     scene.optimizer.projections, seconds, optimizer->description().c_str(),
                     opt.output.c_str());
}

}  // namespace

void add_run_command(CLI::App& app) {
    auto opt = std::make_shared<RunOptions>();
    auto* cmd = app.add_subcommand(
        "run", "Optimise a point set for a scene (default: the built-in default scene)");
    opt->scene.add_to(*cmd);
    cmd->add_option("-o,--output", opt->output,
                    "Point file to write (.txt, .csv, .npy, .bin; error tiles also .h, .tile, "
                    ".exr), or a drawing "
                    "(.svg; .png, .pdf with cairo): a stippling scene as `fsot stipple` draws it, "
                    "any other as a placement");
    cmd->add_option("--colour-by", opt->colour_by,
                    "Placement drawings: colour objects by class (default) or coordinate (c)");
    cmd->add_option(
        "--size-by", opt->size_by,
        "Placement drawings: objects of equal size (default) or sized by coordinate (c)");
    cmd->add_option("--init", opt->init, "Start from this point file instead of white noise");
    cmd->add_option("--log", opt->log, "Write the loss against iterations and time to this CSV");
    cmd->add_option("--log-every", opt->log_every,
                    "Iterations between loss rows (default: 32 rows)")
        ->check(CLI::PositiveNumber);
    cmd->add_flag("-q,--quiet", opt->quiet, "Print nothing but errors");
    cmd->callback([opt] { run(*opt); });
}

}  // namespace fsot::cli
