// `fsot bench`: the CPU backend's speed and quality benchmark (issue 2). Times are compared as
// ratios within one run, and every figure is written with the CPU it was measured on.
#include <chrono>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <thread>
#include <unistd.h>

#include "app/cli/commands.h"
#include "core/analysis/point_measures.h"
#include "core/analysis/power_spectrum.h"
#include "core/analysis/scene_loss.h"
#include "core/analysis/subset.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/image.h"
#include "core/optimizer.h"
#include "core/presets.h"

namespace fsot::cli {
namespace {

struct BenchOptions {
    std::string output;
    int iterations = 4096;
    int threads = 0;
    bool quick = false;
};

std::string cpu_name() {
    std::ifstream in("/proc/cpuinfo");
    std::string line;
    while (std::getline(in, line))
        if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
    return "unknown CPU";
}

double seconds_since(std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

struct Quality {
    double red, blue, all, nn_min, nn_mean;
};

double lfp(const PointSet& p) { return low_frequency_power(power_spectrum(p)); }

Quality two_class_quality(const Scene& s, const PointSet& p) {
    Quality q;
    q.red = lfp(gather(p, select_subset(s, {SubsetSpec::Kind::IndexRange, 0, 0, 0, p.size() / 2})));
    q.blue = lfp(gather(p, select_subset(s, {SubsetSpec::Kind::IndexRange, 0, 0, p.size() / 2, p.size()})));
    q.all = lfp(p);
    NearestNeighbour nn = nearest_neighbour_distance(p, s.domain.boundary == Boundary::Toroidal);
    q.nn_min = nn.min;
    q.nn_mean = nn.mean;
    return q;
}

struct Run {
    double seconds;
    PointSet points;
    std::vector<std::pair<double, double>> loss_curve;  // (seconds, loss) at checkpoints
};

// Runs the scene, timing only the optimizer; with `checkpoints` > 0 the loss is evaluated that
// many times (outside the timed region).
Run timed_run(const Scene& s, int checkpoints = 0) {
    auto opt = make_cpu_optimizer(s);
    Run r{0, {}, {}};
    std::vector<ProjectedTarget> targets;
    if (checkpoints > 0)
        for (std::size_t t = 0; t < s.classes.size(); ++t) targets.push_back(class_target(s, static_cast<int>(t)));
    const int total = s.optimizer.iterations;
    const int chunk = checkpoints > 0 ? std::max(1, total / checkpoints) : total;
    if (checkpoints > 0) r.loss_curve.push_back({0.0, scene_sliced_loss(s, opt->points(), targets)});
    for (int done = 0; done < total;) {
        int now = std::min(chunk, total - done);
        auto t0 = std::chrono::steady_clock::now();
        opt->step(now);
        opt->finish();
        r.seconds += seconds_since(t0);
        done += now;
        if (checkpoints > 0) r.loss_curve.push_back({r.seconds, scene_sliced_loss(s, opt->points(), targets)});
    }
    r.points = opt->points();
    return r;
}

void bench(const BenchOptions& opt) {
    std::ostringstream md;
    auto say = [&](const std::string& line) {
        std::printf("%s\n", line.c_str());
        std::fflush(stdout);
        md << line << "\n";
    };
    char buf[512];
    const int hw = static_cast<int>(std::thread::hardware_concurrency());
    const int threads = opt.threads > 0 ? opt.threads : hw;
    say("# fsot bench (CPU backend)");
    say("");
    std::snprintf(buf, sizeof buf, "CPU: %s, %d hardware threads; runs use %d threads.", cpu_name().c_str(), hw, threads);
    say(buf);
    {
        std::ifstream load("/proc/loadavg");
        std::string one;
        if (load >> one) say("Load average at the start: " + one + " (other jobs on the machine inflate the times).");
    }
    say("");

    // 1. The figure: two-class, 1024 points, K = 256, 4096 iterations.
    Scene s = make_preset("two-class");
    s.optimizer.iterations = opt.quick ? 256 : opt.iterations;
    s.optimizer.threads = threads;
    Run main_run = timed_run(s, opt.quick ? 4 : 16);
    Quality q = two_class_quality(s, main_run.points);
    say("## two-class (1024 points, 256 projections per iteration)");
    say("");
    say("| run | iterations | time (s) | LFP red | LFP blue | LFP union | NN min (union) | NN mean |");
    say("| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |");
    say("| authors' CPU code (reference-implementation.md) | 4096 | 340 to 430 | 0.0095 | 0.0095 | 0.006 | >= 0.6 | |");
    std::snprintf(buf, sizeof buf, "| fsot, exact uniform bins | %d | %.2f | %.4f | %.4f | %.4f | %.3f | %.3f |",
                  s.optimizer.iterations, main_run.seconds, q.red, q.blue, q.all, q.nn_min, q.nn_mean);
    say(buf);
    const bool pass = q.red <= 0.0095 && q.blue <= 0.0095 && q.all <= 0.006 && q.nn_min >= 0.6;
    std::snprintf(buf, sizeof buf, "\nQuality goal (LFP <= 0.0095 per half, <= 0.006 union, NN min >= 0.6): %s. "
                  "Speed: %.0fx to %.0fx faster than the authors' code on its 2-core machine (goal: <= 10 s).",
                  pass ? "met" : "NOT met", 340 / main_run.seconds, 430 / main_run.seconds);
    say(buf);
    say("");
    say("LFP: mean radial power over 0 < |k| < 0.5 sqrt(m), ring means averaged (white noise 1.0);"
        " NN: nearest-neighbour distance over the hexagonal spacing sqrt(2 / (sqrt(3) m)).");
    say("");
    say("Loss (the scene's sliced W2 objective, eq. 7) against optimizer time:");
    say("");
    say("| time (s) | loss |");
    say("| ---: | ---: |");
    for (auto [t, l] : main_run.loss_curve) {
        std::snprintf(buf, sizeof buf, "| %.2f | %.3e |", t, l);
        say(buf);
    }
    say("");

    // 2. Variants as ratios, same run: threads, and a point-sampled uniform target (what the
    // authors' code does: 3 m samples per projection) against the closed-form bins.
    const int short_iterations = opt.quick ? 64 : 1024;
    Scene base = s;
    base.optimizer.iterations = short_iterations;
    Run exact = timed_run(base);
    Scene one = base;
    one.optimizer.threads = 1;
    Run single = timed_run(one);
    // a 1 x 1 white image is the uniform density, but sampled like any image
    const std::string flat = "/tmp/fsot_bench_flat_" + std::to_string(::getpid()) + ".pgm";
    write_image_8bit(flat, 1, 1, 1, {255});
    Scene sampled = base;
    for (auto& c : sampled.classes) c.target = TargetSpec::image(flat);
    Run samp = timed_run(sampled);
    std::remove(flat.c_str());
    Quality qe = two_class_quality(base, exact.points), qs = two_class_quality(base, samp.points);
    std::snprintf(buf, sizeof buf, "## Variants (two-class, %d iterations)", short_iterations);
    say(buf);
    say("");
    say("| variant | time (s) | time ratio | LFP red | LFP blue | LFP union | NN min |");
    say("| --- | ---: | ---: | ---: | ---: | ---: | ---: |");
    auto row = [&](const std::string& name, const Run& r, const Quality& qq) {
        std::snprintf(buf, sizeof buf, "| %s | %.2f | %.2f | %.4f | %.4f | %.4f | %.3f |", name.c_str(), r.seconds,
                      r.seconds / exact.seconds, qq.red, qq.blue, qq.all, qq.nn_min);
        say(buf);
    };
    row("exact uniform bins, " + std::to_string(threads) + " threads", exact, qe);
    row("exact uniform bins, 1 thread", single, two_class_quality(base, single.points));
    row("sampled uniform target (c = 3, stratified)", samp, qs);
    std::string text = md.str();
    if (!opt.output.empty())
        write_file_atomically(opt.output, [&](std::ostream& out) { out << text; });
}

}  // namespace

void add_bench_command(CLI::App& app) {
    auto opt = std::make_shared<BenchOptions>();
    auto* cmd = app.add_subcommand("bench", "CPU speed and quality benchmark (two-class, the paper's Fig. 8 problem)");
    cmd->add_option("-o,--output", opt->output, "Also write the report (Markdown) to this file");
    cmd->add_option("--iterations", opt->iterations, "Iterations of the main run (default 4096)")->check(CLI::PositiveNumber);
    cmd->add_option("--threads", opt->threads, "CPU threads (default: all)");
    cmd->add_flag("--quick", opt->quick, "Short runs (for tests)");
    cmd->callback([opt] { bench(*opt); });
}

}  // namespace fsot::cli
