#include "app/cli/bench_case_run.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iomanip>

#include "app/backend/backend.h"
#include "app/cli/bench_cases.h"
#include "app/cli/bench_gpu_support.h"
#include "app/cli/bench_machine.h"
#include "app/cli/bench_quality.h"
#include "core/error.h"

namespace fsot::cli {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
    return std::chrono::duration<double>(Clock::now() - t0).count();
}

// Peak resident and device memory over the optimizer's phases only: the peak is reset before
// each phase (after the quality measures have given their memory back) and read after it.
class MemoryWatch {
  public:
    explicit MemoryWatch(bool device) : device_(device) {}
    void start_phase() {
        release_free_memory();
        reset_peak_resident();
    }
    void end_phase() {
        peak_ = std::max(peak_, peak_resident_bytes());
        std::size_t used = 0;
        if (device_ && device_memory_in_use(&used)) device_peak_ = std::max(device_peak_, used);
    }
    std::size_t peak() const { return peak_; }
    std::size_t device_peak() const { return device_peak_; }

  private:
    bool device_;  // watch device memory too (CUDA runs only: CPU runs must not start CUDA)
    std::size_t peak_ = 0, device_peak_ = 0;
};

void write_curve(std::ostream& out, std::uint64_t iteration, double seconds,
                 const std::vector<SubsetMeasure>& q) {
    char buf[256];
    for (const SubsetMeasure& m : q) {
        std::snprintf(buf, sizeof buf, "curve,%llu,%.6f,%s,%zu,%s,%.9g\n",
                      static_cast<unsigned long long>(iteration), seconds, m.subset.c_str(),
                      m.points, m.measure.c_str(), m.value);
        out << buf;
    }
    out.flush();
}

template <typename T>
void write_run(std::ostream& out, const char* key, const T& value) {
    out << "run," << key << "," << value << "\n";
}

}  // namespace

std::vector<int> checkpoint_iterations(int total, bool sparse) {
    std::vector<int> marks;
    const double factor = sparse ? 2.0 : std::sqrt(2.0);
    for (double x = 1; x < total; x *= factor) {
        const int it = static_cast<int>(std::lround(x));
        if (marks.empty() || it > marks.back()) marks.push_back(it);
    }
    if (total > 0 && (marks.empty() || marks.back() < total)) marks.push_back(total);
    return marks;
}

void run_case(const CaseRunOptions& opt, std::ostream& out) {
    out << std::setprecision(9);
    const BenchCase& c = bench_case(opt.case_name);
    std::string source;
    Scene scene = resolve_case(c, opt.assets_dir, opt.quick, &source);
    scene.optimizer.backend = backend_from_string(opt.backend);
    scene.optimizer.threads = opt.threads;
    const CaseQuality quality(scene, c.subsets, opt.quick, opt.backend == "cuda");
    const int total = scene.optimizer.iterations;

    const bool cuda = opt.backend == "cuda";
    MemoryWatch memory(cuda);
    std::size_t device_before = 0;
    const bool gpu_memory =
        cuda && device_memory_in_use(&device_before);  // creates the context first
    release_free_memory();
    const std::size_t rss_before = resident_bytes();

    // Set-up: construction and a short warm-up (first-use costs: module loading, page faults),
    // then back to the seed's initial points; the run that follows is the same as a fresh one.
    memory.start_phase();
    auto t_setup = Clock::now();
    std::unique_ptr<Optimizer> optimizer = make_optimizer(scene);
    optimizer->step(std::min(2, total));
    optimizer->reset(scene.optimizer.seed);
    optimizer->finish();
    const double setup_seconds = seconds_since(t_setup);
    memory.end_phase();

    write_curve(out, 0, 0.0, quality.measure(optimizer->points()));
    const bool sparse = scene.points.count > 65536;  // measures of large sets take seconds
    double seconds = 0, cpu_seconds = 0;
    int done = 0;
    const char* stopped = "iterations";
    for (int mark : checkpoint_iterations(total, sparse)) {
        memory.start_phase();
        const auto t0 = Clock::now();
        const double c0 = process_cpu_seconds();
        optimizer->step(mark - done);
        optimizer->finish();
        seconds += seconds_since(t0);
        cpu_seconds += process_cpu_seconds() - c0;
        memory.end_phase();
        done = mark;
        write_curve(out, static_cast<std::uint64_t>(done), seconds,
                    quality.measure(optimizer->points()));
        if (done < total && seconds >= opt.budget_seconds) {
            stopped = "budget";
            break;
        }
    }

    write_run(out, "source", source);
    write_run(out, "description", optimizer->description());
    write_run(out, "points", scene.points.count);
    write_run(out, "dim", scene.domain.dim);
    write_run(out, "classes", scene.classes.size());
    write_run(out, "projections", scene.optimizer.projections);
    write_run(out, "iterations_planned", total);
    write_run(out, "iterations_done", done);
    write_run(out, "seconds", seconds);
    write_run(out, "cpu_seconds", cpu_seconds);
    write_run(out, "setup_seconds", setup_seconds);
    write_run(out, "stopped_by", stopped);
    write_run(out, "headline", quality.headline());
    write_run(out, "rss_before_bytes", rss_before);
    write_run(out, "peak_rss_bytes", memory.peak());
    if (gpu_memory)
        write_run(out, "device_bytes",
                  memory.device_peak() - std::min(memory.device_peak(), device_before));

    if (runs_on_gpu(*optimizer) && done > 0) {
        // The same iterations again in one segment: the time without the checkpoints' pauses.
        optimizer->reset(scene.optimizer.seed);
        optimizer->finish();
        const auto t0 = Clock::now();
        optimizer->step(done);
        optimizer->finish();
        write_run(out, "seconds_unsegmented", seconds_since(t0));
        write_run(out, "floor_seconds_per_iteration", sort_floor_seconds_per_iteration(scene));
    }
    out.flush();
}

}  // namespace fsot::cli
