#pragma once
// What `fsot bench` gathered from its child runs, and the files it writes from it.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "app/cli/bench_cases.h"
#include "app/cli/bench_machine.h"
#include "app/cli/bench_sweep.h"

namespace fsot::cli {

struct CurvePoint {
    std::uint64_t iteration = 0;
    double seconds = 0;
    std::string subset;
    std::size_t points = 0;
    std::string measure;
    double value = 0;
};

// The headline (worst subset) of one checkpoint.
struct Checkpoint {
    std::uint64_t iteration;
    double seconds;
    double headline;
};

struct CaseResult {
    const BenchCase* bench_case = nullptr;
    std::string backend;
    std::string status = "ok";               // or "skipped: ..." / "failed: ..."
    std::map<std::string, std::string> run;  // the child's run,KEY,VALUE lines
    std::vector<CurvePoint> curve;
    std::size_t child_max_rss = 0;

    bool ok() const { return status == "ok"; }
    double number(const std::string& key) const;  // NaN when absent
    std::string text(const std::string& key) const;
    std::vector<Checkpoint> headline_curve() const;
    // First checkpoint whose headline is at most `quality`; seconds or NaN.
    double seconds_to(double quality) const;
    double best_headline() const;
};

struct SweepResult {
    SweepPoint point;
    std::string backend;
    std::string status = "ok";
    std::map<std::string, std::string> values;
    std::size_t child_max_rss = 0;

    double number(const std::string& key) const;
    // Peak resident memory of the optimizer's phases over what the process held before it.
    double working_bytes() const;
};

struct BenchReport {
    Machine machine;
    std::string load_at_end;
    bool quick = false;
    int threads = 0;
    double wall_seconds = 0;
    std::vector<CaseResult> cases;
    std::vector<SweepResult> sweeps;
    std::vector<std::string> plots;  // PNG file names written, or empty
    std::string plot_note;           // why there are none, when there are none
};

// curves.csv, runs.csv, quoted.csv and sweeps.csv in `dir`.
void write_csv_files(const BenchReport& report, const std::string& dir);
// summary.md's text.
std::string summary_markdown(const BenchReport& report);

}  // namespace fsot::cli
