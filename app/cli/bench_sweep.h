#pragma once
// Scaling sweeps (docs/bench.md): time per iteration and working memory as the point count, the
// number of classes and the dimension grow, for exact (closed-form) and sampled uniform targets.
// Each point runs in a child process of `fsot bench`, so its peak memory is its own.
#include <ostream>
#include <string>
#include <vector>

namespace fsot::cli {

struct SweepPoint {
    std::string sweep;   // "n", "classes" or "dim"
    std::string target;  // "exact" or "sampled"
    std::size_t n = 0;
    int classes = 1;  // class 0 is the union; classes 1.. are equal slices of the index range
    int dim = 2;
    int projections = 64;

    std::string to_text() const;  // "n:exact:1048576:1:2:64", for the child's command line
    static SweepPoint from_text(const std::string& text);  // throws an Error
};

// The points of one sweep ("n", "classes" or "dim"); `quick` keeps them small.
std::vector<SweepPoint> sweep_points(const std::string& sweep, bool quick);

// Times one point on `backend` in this process and writes "sweep,KEY,VALUE" lines:
// seconds_per_iteration, iterations_timed, mean_kept, rss_before_bytes, peak_rss_bytes,
// device_bytes (GPU), description.
void run_sweep_point(const SweepPoint& point, const std::string& backend, int threads, bool quick,
                     std::ostream& out);

}  // namespace fsot::cli
