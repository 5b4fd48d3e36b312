#include "app/cli/bench_sweep.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iomanip>
#include <sstream>

#include "app/backend/backend.h"
#include "app/cli/bench_gpu_support.h"
#include "app/cli/bench_machine.h"
#include "core/error.h"
#include "core/image.h"
#include "core/optimizer.h"

namespace fsot::cli {
namespace {

using Clock = std::chrono::steady_clock;

// A sampled uniform target: a 1 x 1 white image is the uniform density, but the optimizer
// samples it as it samples any image (uniform over the coordinates beyond the first two).
class FlatImage {
  public:
    FlatImage() : path_("/tmp/fsot_bench_flat_" + std::to_string(::getpid()) + ".pgm") {
        write_image_8bit(path_, 1, 1, 1, {255});
    }
    ~FlatImage() { std::remove(path_.c_str()); }
    const std::string& path() const { return path_; }

  private:
    std::string path_;
};

Scene sweep_scene(const SweepPoint& p, const std::string& image) {
    Scene s;
    s.name = "sweep-" + p.sweep;
    s.domain.dim = p.dim;
    s.points.count = p.n;
    s.optimizer.projections = p.projections;
    auto add = [&](const std::string& name, double weight, double lo, double hi) {
        ClassSpec c;
        c.name = name;
        c.weight = weight;
        c.function = ClassFunction::box(lo, hi);
        if (!image.empty()) c.target = TargetSpec::image(image);
        s.classes.push_back(c);
    };
    // Half the projections optimise the union, half one of the slices.
    add("all", 1.0, 0.0, 1.0);
    const int slices = p.classes - 1;
    for (int k = 0; k < slices; ++k)
        add("slice" + std::to_string(k), 1.0 / slices, double(k) / slices, double(k + 1) / slices);
    s.validate();
    return s;
}

}  // namespace

std::string SweepPoint::to_text() const {
    return sweep + ":" + target + ":" + std::to_string(n) + ":" + std::to_string(classes) + ":" +
           std::to_string(dim) + ":" + std::to_string(projections);
}

SweepPoint SweepPoint::from_text(const std::string& text) {
    std::vector<std::string> f;
    std::stringstream in(text);
    for (std::string part; std::getline(in, part, ':');) f.push_back(part);
    if (f.size() != 6) throw Error("bench: bad sweep point '" + text + "'");
    SweepPoint p;
    p.sweep = f[0];
    p.target = f[1];
    p.n = std::stoull(f[2]);
    p.classes = std::stoi(f[3]);
    p.dim = std::stoi(f[4]);
    p.projections = std::stoi(f[5]);
    return p;
}

std::vector<SweepPoint> sweep_points(const std::string& sweep, bool quick) {
    std::vector<SweepPoint> out;
    // The dimension sweep adds the optimizer's own choice, "auto" (exact up to a dimension,
    // sampled above: core/target_distribution.h), to the two forced ways.
    const std::vector<const char*> targets =
        sweep == "dim" ? std::vector<const char*>{"exact", "sampled", "auto"}
                       : std::vector<const char*>{"exact", "sampled"};
    for (const char* target : targets) {
        SweepPoint p;
        p.sweep = sweep;
        p.target = target;
        if (sweep == "n") {
            const std::vector<std::size_t> ns =
                quick ? std::vector<std::size_t>{1024, 4096}
                      : std::vector<std::size_t>{1024, 4096, 16384, 65536, 262144, 1048576};
            for (std::size_t n : ns) {
                p.n = n;
                out.push_back(p);
            }
        } else if (sweep == "classes") {
            p.n = quick ? 4096 : 65536;
            for (int c : quick ? std::vector<int>{1, 16}
                               : std::vector<int>{1, 4, 16, 64, 256, 1024, 4096}) {
                p.classes = c;
                out.push_back(p);
            }
        } else if (sweep == "dim") {
            p.n = quick ? 1024 : 4096;  // exact bins in 8D take seconds per iteration even so
            for (int d = 2; d <= (quick ? 3 : 8); ++d) {
                p.dim = d;
                out.push_back(p);
            }
        } else {
            throw Error("--sweep: unknown sweep '" + sweep + "' (known: n, classes, dim)");
        }
    }
    return out;
}

void run_sweep_point(const SweepPoint& p, const std::string& backend, int threads, bool quick,
                     std::ostream& out) {
    out << std::setprecision(9);
    std::unique_ptr<FlatImage> image;
    if (p.target == "sampled") image = std::make_unique<FlatImage>();
    // Exact: the closed form in every dimension (this child's only scene: the optimizer reads the
    // limit once per process). Auto: the optimizer's default limit.
    else if (p.target == "exact")
        ::setenv("FSOT_EXACT_UNIFORM_MAX_DIM", "8", 1);
    else if (p.target != "auto")
        throw Error("bench: unknown sweep target '" + p.target + "'");
    Scene scene = sweep_scene(p, image ? image->path() : "");
    scene.optimizer.backend = backend_from_string(backend);
    scene.optimizer.threads = threads;
    const double mean_kept = mean_kept_points(scene);

    // Device memory is watched on CUDA runs only: a CPU run must not start CUDA.
    std::size_t device_before = 0, device_peak = 0;
    const bool gpu_memory = backend == "cuda" && device_memory_in_use(&device_before);
    release_free_memory();
    const std::size_t rss_before = resident_bytes();
    reset_peak_resident();

    std::unique_ptr<Optimizer> optimizer = make_optimizer(scene);
    const auto t_warm = Clock::now();
    optimizer->step(1);  // warm-up: first-use costs
    optimizer->finish();
    const double warm_up = std::chrono::duration<double>(Clock::now() - t_warm).count();
    // Whole iterations until a second has passed (at least 2, at most 64; 1 where an iteration
    // takes seconds, as exact targets in high dimension do, or in quick mode).
    const double min_seconds = quick ? 0.0 : 1.0;
    const int min_iterations = quick || warm_up > 5 ? 1 : 2;
    int timed = 0;
    const auto t0 = Clock::now();
    const double c0 = process_cpu_seconds();
    double seconds = 0;
    while (timed < min_iterations || (seconds < min_seconds && timed < 64)) {
        optimizer->step(1);
        optimizer->finish();
        ++timed;
        seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    }
    const double cpu_seconds = process_cpu_seconds() - c0;
    const std::size_t peak = peak_resident_bytes();
    if (gpu_memory) device_memory_in_use(&device_peak);

    out << "sweep,seconds_per_iteration," << seconds / timed << "\n"
        << "sweep,cpu_seconds_per_iteration," << cpu_seconds / timed << "\n"
        << "sweep,iterations_timed," << timed << "\n"
        << "sweep,mean_kept," << mean_kept << "\n"
        << "sweep,rss_before_bytes," << rss_before << "\n"
        << "sweep,peak_rss_bytes," << peak << "\n"
        << "sweep,description," << optimizer->description() << "\n";
    if (gpu_memory)
        out << "sweep,device_bytes," << (device_peak - std::min(device_peak, device_before))
            << "\n";
    out.flush();
}

}  // namespace fsot::cli
