// `fsot bench-gpu`: the CUDA backend's speed benchmark (issue 4). For each scene it times the GPU
// optimizer (quality checked at checkpoints on the device: per-class low-frequency power from
// GPU spectra), the CPU backend on the same scene, and the floor of the work (CUB sorting K x m
// keys per iteration on the same card), and prints a Markdown table.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "app/backend.h"
#include "app/cli/commands.h"
#include "core/analysis/point_measures.h"
#include "core/analysis/power_spectrum.h"
#include "core/analysis/subset.h"
#include "core/class_members.h"
#include "core/error.h"
#include "core/optimizer.h"
#include "core/presets.h"
#ifdef FSOT_HAVE_CUDA
#include "gpu/cuda_optimizer.h"
#endif

namespace fsot::cli {
namespace {

struct BenchGpuOptions {
    std::vector<std::string> cases = {"4096x1", "4096x7", "262144x1"};
    int cpu_iterations = -1;   // -1: all for small scenes, 8 for large ones
    int large_cpu_iterations = 8;
    double iteration_scale = 1.0;
    std::string output;
};

#ifdef FSOT_HAVE_CUDA

struct Subset {
    std::string name;
    std::vector<std::size_t> index;
};

struct BenchCase {
    std::string name;
    Scene scene;
    std::vector<Subset> subsets;
    double paper_seconds;  // Quadro RTX 8000, paper section 7.3
    double budget_seconds; // the issue's H100 budget
    double target_lfp;     // quality to reach (every subset)
};

std::vector<std::size_t> coordinate_range(const Scene& s, double lo, double hi) {
    std::vector<std::size_t> v;
    for (std::size_t i = 0; i < s.points.count; ++i) {
        double c = s.index_coordinate(i);
        if (c >= lo && c < hi) v.push_back(i);
    }
    return v;
}

SpectrumOptions lfp_options(std::size_t m) {
    SpectrumOptions o;  // just past 0.5 sqrt(m): all low_frequency_power() needs
    o.radius = static_cast<int>(std::ceil(0.5 * std::sqrt(double(m)))) + 1;
    return o;
}

// Per-subset low-frequency power (the analysis API's measure) of the GPU's points, from GPU
// spectra of the device-resident points.
std::vector<double> gpu_lfp(const CudaOptimizer& opt, const std::vector<Subset>& subsets) {
    std::vector<double> v;
    for (const Subset& s : subsets) v.push_back(low_frequency_power(opt.spectrum(s.index, lfp_options(s.index.size()))));
    return v;
}

// The same from CPU spectra of host points.
std::vector<double> cpu_lfp(const PointSet& p, const std::vector<Subset>& subsets) {
    std::vector<double> v;
    for (const Subset& s : subsets)
        v.push_back(low_frequency_power(power_spectrum(gather(p, s.index), lfp_options(s.index.size()))));
    return v;
}

double worst(const std::vector<double>& v) {
    double w = 0;
    for (double x : v) w = std::max(w, x);
    return w;
}

// Mean kept-set size of a projection: sum over classes of kappa_t E_z[m_t(z)].
double mean_kept(const Scene& s) {
    double total_w = 0, sum = 0;
    for (const ClassSpec& c : s.classes) {
        if (c.weight <= 0) continue;
        ClassMembers m = build_class_members(s, c);
        double e = 0;
        const int steps = 4096;
        for (int q = 0; q < steps; ++q) e += double(m.kept_entries((q + 0.5) / steps));
        e /= steps;
        if (m.pixel) e *= s.points.spp;
        sum += c.weight * e;
        total_w += c.weight;
    }
    return sum / total_w;
}

std::vector<BenchCase> make_cases(const BenchGpuOptions& opt) {
    std::vector<BenchCase> out;
    for (const std::string& name : opt.cases) {
        BenchCase c;
        c.name = name;
        if (name == "4096x1" || name == "262144x1" || name == "1048576x1") {
            c.scene = make_preset("blue-noise");
            c.scene.points.count = name == "4096x1" ? 4096 : name == "262144x1" ? 262144 : 1048576;
            c.subsets.push_back({"all", coordinate_range(c.scene, 0, 1)});
            c.paper_seconds = name == "4096x1" ? 40 : name == "262144x1" ? 3840 : 0;
            c.budget_seconds = name == "4096x1" ? 0.25 : name == "262144x1" ? 30 : 0;
            c.target_lfp = 0.0059;  // Paulin et al. 2020 at 4096 points (the paper improves on it)
            if (name != "4096x1") {
                // the paper's count; the preset's step (tuned at 4096 points) converges too
                // slowly for large sets, which take a full step (docs/algorithm.md)
                c.scene.optimizer.iterations = name == "262144x1" ? 2000 : 3000;
                c.scene.optimizer.step_size = 2.0;
            }
        } else if (name == "4096x7") {
            c.scene = make_preset("three-class");
            c.scene.points.count = 4096;
            const double a = 1.0 / 3.0, b = 2.0 / 3.0;
            auto r = coordinate_range(c.scene, 0, a), g = coordinate_range(c.scene, a, b),
                 bl = coordinate_range(c.scene, b, 1);
            auto join = [](std::vector<std::size_t> x, const std::vector<std::size_t>& y) {
                x.insert(x.end(), y.begin(), y.end());
                return x;
            };
            c.subsets = {{"R", r}, {"G", g}, {"B", bl}, {"RG", join(r, g)}, {"GB", join(g, bl)},
                         {"BR", join(bl, r)}, {"RGB", coordinate_range(c.scene, 0, 1)}};
            c.paper_seconds = 71;
            c.budget_seconds = 0.5;
            c.target_lfp = 0.0095;  // the authors' two-class code per class (reference-implementation.md)
        } else {
            throw Error("bench-gpu: unknown case '" + name + "' (known: 4096x1, 4096x7, 262144x1, 1048576x1)");
        }
        c.scene.optimizer.iterations =
            std::max(1, static_cast<int>(std::lround(c.scene.optimizer.iterations * opt.iteration_scale)));
        c.scene.optimizer.threads = 0;
        c.scene.validate();
        out.push_back(std::move(c));
    }
    return out;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void bench(const BenchGpuOptions& opt) {
    std::string device;
    if (!cuda_device_present(&device)) throw Error("bench-gpu: no CUDA device is present");
    std::string report;
    auto say = [&](const std::string& line) {
        std::printf("%s\n", line.c_str());
        std::fflush(stdout);
        report += line + "\n";
    };
    char buf[1024];
    say("# fsot bench-gpu on " + device);
    say("");
    say("| scene | K x iterations | GPU s (ms/it.) | GPU s to goal | GPU s to CPU quality (5%) | budget s | paper s | worst LFP GPU (goal) | worst LFP CPU | NN min GPU | floor s (ms/it.) | x floor | CPU s (it. timed) | CPU/GPU |");
    say("| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |");
    for (BenchCase& c : make_cases(opt)) {
        const Scene& s = c.scene;
        const int total = s.optimizer.iterations, K = s.optimizer.projections;
        // CPU on the same scene (all iterations for small scenes: quality too).
        int cpu_it = opt.cpu_iterations >= 0 ? opt.cpu_iterations
                     : s.points.count > 500000 ? std::min(2, opt.large_cpu_iterations)
                     : s.points.count > 16384 ? opt.large_cpu_iterations : total;
        cpu_it = std::min(cpu_it, total);
        double cpu_seconds = 0, cpu_worst = -1;
        std::string cpu_quality = "-";
        if (cpu_it > 0) {
            Scene cs = s;
            cs.optimizer.backend = BackendChoice::Cpu;
            auto cpu = make_cpu_optimizer(cs);
            auto t0 = std::chrono::steady_clock::now();
            cpu->step(cpu_it);
            cpu->finish();
            cpu_seconds = seconds_since(t0) * double(total) / double(cpu_it);
            if (cpu_it == total) {
                cpu_worst = worst(cpu_lfp(cpu->points(), c.subsets));
                std::snprintf(buf, sizeof buf, "%.4f", cpu_worst);
                cpu_quality = buf;
            }
        }
        Scene gs = s;
        gs.optimizer.backend = BackendChoice::Cuda;
        auto t_setup = std::chrono::steady_clock::now();
        auto opt_gpu = make_optimizer(gs);
        auto* gpu = dynamic_cast<CudaOptimizer*>(opt_gpu.get());
        gpu->step(8);  // warm-up: module loading, first graph launches
        gpu->finish();
        gpu->reset(s.optimizer.seed);
        const double setup = seconds_since(t_setup);

        // Timed run in segments; quality checked between segments, outside the timing.
        std::vector<int> marks;
        for (int it = 16; it < total; it *= 2) marks.push_back(it);
        marks.push_back(total);
        double gpu_seconds = 0, to_target = -1, to_cpu = -1;
        int done = 0;
        std::string curve;
        std::vector<double> lfp_gpu;
        for (int mark : marks) {
            auto t0 = std::chrono::steady_clock::now();
            gpu->step(mark - done);
            gpu->finish();
            gpu_seconds += seconds_since(t0);
            done = mark;
            lfp_gpu = gpu_lfp(*gpu, c.subsets);
            if (to_target < 0 && worst(lfp_gpu) <= c.target_lfp) to_target = gpu_seconds;
            if (to_cpu < 0 && cpu_worst >= 0 && worst(lfp_gpu) <= 1.05 * cpu_worst) to_cpu = gpu_seconds;
            std::snprintf(buf, sizeof buf, "%s%d:%.4f", curve.empty() ? "" : " ", mark, worst(lfp_gpu));
            curve += buf;
        }
        const PointSet final_points = gpu->points();
        const NearestNeighbour nn = nearest_neighbour_distance(final_points, s.domain.boundary == Boundary::Toroidal);
        // One untimed-segment run for the total alone (no checkpoints), for the record.
        gpu->reset(s.optimizer.seed);
        auto t_plain = std::chrono::steady_clock::now();
        gpu->step(total);
        gpu->finish();
        const double plain_seconds = seconds_since(t_plain);

        // Floor: sorting K x E[m] keys per iteration at CUB's rate on this card.
        const double em = mean_kept(s);
        SortFloor floor = cuda_sort_floor(s.points.count, K, 10);
        const double per_key = floor.best() / (double(K) * double(s.points.count));
        const double floor_seconds = per_key * K * em * total;

        std::snprintf(buf, sizeof buf,
                      "| %s (%zu points) | %d x %d | %.3f (%.3f) | %s | %s | %.2f | %.0f | %.4f (%.4f) | %s | %.3f | %.3f (%.3f) | %.1f | %.2f (%d) | %.0f |",
                      c.name.c_str(), s.points.count, K, total, plain_seconds, 1e3 * plain_seconds / total,
                      to_target >= 0 ? std::to_string(to_target).substr(0, 6).c_str() : "not reached",
                      to_cpu >= 0 ? std::to_string(to_cpu).substr(0, 6).c_str() : cpu_worst >= 0 ? "not reached" : "-",
                      c.budget_seconds, c.paper_seconds, worst(lfp_gpu), c.target_lfp, cpu_quality.c_str(), nn.min,
                      floor_seconds, 1e3 * floor_seconds / total, plain_seconds / floor_seconds, cpu_seconds, cpu_it,
                      cpu_seconds > 0 ? cpu_seconds / plain_seconds : 0.0);
        say(buf);
        std::string detail = "  - " + c.name + ": setup " + std::to_string(setup).substr(0, 5) +
                             " s; mean kept set " + std::to_string(em).substr(0, 8) +
                             "; CUB sort of " + std::to_string(K) + " x " + std::to_string(s.points.count) +
                             ": segmented " + std::to_string(floor.segmented_seconds * 1e3).substr(0, 6) +
                             " ms, radix " + std::to_string(floor.radix_seconds * 1e3).substr(0, 6) +
                             " ms; GPU LFP by subset:";
        for (std::size_t q = 0; q < lfp_gpu.size(); ++q) {
            std::snprintf(buf, sizeof buf, " %s %.4f", c.subsets[q].name.c_str(), lfp_gpu[q]);
            detail += buf;
        }
        std::snprintf(buf, sizeof buf, "; NN mean %.3f; worst LFP by iteration: ", nn.mean);
        detail += buf + curve;
        say(detail);
    }
    if (!opt.output.empty()) {
        FILE* f = std::fopen(opt.output.c_str(), "w");
        if (!f) throw Error("bench-gpu: cannot write '" + opt.output + "'");
        std::fputs(report.c_str(), f);
        std::fclose(f);
    }
}

#else

void bench(const BenchGpuOptions&) {
    throw Error("bench-gpu: this build has no CUDA backend");
}

#endif

}  // namespace

void add_bench_gpu_command(CLI::App& app) {
    auto opt = std::make_shared<BenchGpuOptions>();
    auto* cmd = app.add_subcommand("bench-gpu", "Speed benchmark of the CUDA backend (needs a GPU)");
    cmd->add_option("--case", opt->cases, "Scenes: 4096x1, 4096x7, 262144x1, 1048576x1");
    cmd->add_option("--cpu-iterations", opt->cpu_iterations,
                    "CPU iterations to time per scene (-1: all for small scenes, a few for large)");
    cmd->add_option("--large-cpu-iterations", opt->large_cpu_iterations, "CPU iterations for large scenes");
    cmd->add_option("--iteration-scale", opt->iteration_scale, "Multiply each scene's iteration count");
    cmd->add_option("-o,--output", opt->output, "Also write the Markdown report here");
    cmd->callback([opt] { bench(*opt); });
}

}  // namespace fsot::cli
