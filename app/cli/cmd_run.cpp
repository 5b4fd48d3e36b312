#include <chrono>
#include <cstdio>

#include "app/backend.h"
#include "app/cli/commands.h"
#include "app/cli/progress.h"
#include "app/cli/scene_options.h"
#include "core/error.h"
#include "core/point_io.h"

namespace fsot::cli {
namespace {

struct RunOptions {
    SceneOptions scene;
    std::string output = "points.txt";
    std::string init;
    bool quiet = false;
};

void run(const RunOptions& opt) {
    Scene scene = opt.scene.resolve();
    point_format_from_path(opt.output);  // fail on a bad extension before the work, not after
    std::string notice;
    auto optimizer = make_optimizer(scene, &notice);
    if (!opt.quiet) std::fprintf(stderr, "%s\n", notice.c_str());
    if (!opt.init.empty()) optimizer->set_points(read_points(opt.init, scene.domain.dim));

    const int total = scene.optimizer.iterations;
    ProgressBar bar(static_cast<std::uint64_t>(total));
    auto start = std::chrono::steady_clock::now();
    const int chunk = 16;
    for (int done = 0; done < total;) {
        int now = std::min(chunk, total - done);
        optimizer->step(now);
        done += now;
        bar.update(static_cast<std::uint64_t>(done));
    }
    bar.finish();
    double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    write_points(opt.output, optimizer->points(), scene);
    if (!opt.quiet)
        std::fprintf(stderr, "%s: %zu points, %d iterations x %d projections in %.3f s (%s) -> %s\n",
                     scene.name.empty() ? "scene" : scene.name.c_str(), scene.points.count, total,
                     scene.optimizer.projections, seconds, optimizer->description().c_str(), opt.output.c_str());
}

}  // namespace

void add_run_command(CLI::App& app) {
    auto opt = std::make_shared<RunOptions>();
    auto* cmd = app.add_subcommand("run", "Optimise a point set for a scene (default: the built-in default scene)");
    opt->scene.add_to(*cmd);
    cmd->add_option("-o,--output", opt->output, "Point file to write (.txt, .csv, .npy, .bin)");
    cmd->add_option("--init", opt->init, "Start from this point file instead of white noise");
    cmd->add_flag("-q,--quiet", opt->quiet, "Print nothing but errors");
    cmd->callback([opt] { run(*opt); });
}

}  // namespace fsot::cli
