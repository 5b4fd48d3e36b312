#pragma once
// One benchmark case on one backend, run in this process (a child of `fsot bench`, so that its
// peak memory is its own): the optimizer is timed in segments ending at log-spaced iterations,
// each timing finished work, and every subset's quality is measured between segments, outside
// the timing.
#include <ostream>
#include <string>
#include <vector>

namespace fsot::cli {

struct CaseRunOptions {
    std::string case_name;
    std::string backend;          // "cpu" or "cuda"
    std::string assets_dir;       // where assets/scenes lives
    double budget_seconds = 120;  // stop after the segment that passes this much optimizer time
    int threads = 0;
    bool quick = false;
};

// Writes one line per measurement and per run fact:
//   curve,ITERATION,SECONDS,SUBSET,POINTS,MEASURE,VALUE
//   run,KEY,VALUE
void run_case(const CaseRunOptions& options, std::ostream& out);

// Iterations after which quality is measured: 1, 2, 3, 4, 6, 8, 11, 16, ... (about two per
// octave, one per octave when `sparse`), ending with `total`.
std::vector<int> checkpoint_iterations(int total, bool sparse);

}  // namespace fsot::cli
