// The files of `fsot bench`: CSV for plots and other tools, and summary.md for people. Speed
// ratios appear only at equal work or equal quality, never in quick mode, and figures of other
// programs only as quoted, with their source.
#include <cmath>
#include <cstdio>
#include <sstream>

#include "app/cli/bench_results.h"
#include "core/atomic_file.h"

namespace fsot::cli {
namespace {

std::string fmt(const char* format, double v) {
    if (!std::isfinite(v)) return "-";
    char buf[64];
    std::snprintf(buf, sizeof buf, format, v);
    return buf;
}

// Three significant digits, for times and qualities spanning decades.
std::string sig(double v) { return fmt("%.3g", v); }
std::string mb(double bytes) { return fmt("%.1f", bytes / (1024.0 * 1024.0)); }

std::string csv_number(double v) {
    if (!std::isfinite(v)) return "nan";
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.9g", v);
    return buf;
}

// Commas would split a CSV field: the few free texts written here have none but descriptions.
std::string csv_text(std::string s) {
    for (char& c : s)
        if (c == ',') c = ';';
    return s;
}

const std::string& case_name(const CaseResult& r) { return r.bench_case->name; }

// The optimizer seconds per iteration without checkpoint pauses (GPU) or with them (CPU: none).
double seconds_per_iteration(const CaseResult& r) {
    const double done = r.number("iterations_done");
    const double plain = r.number("seconds_unsegmented");
    return (std::isfinite(plain) ? plain : r.number("seconds")) / done;
}

double times_floor(const CaseResult& r) {
    const double floor = r.number("floor_seconds_per_iteration");
    return floor > 0 ? seconds_per_iteration(r) / floor : NAN;
}

// Seconds at the checkpoint of `iteration`, NaN when the run did not get there.
double seconds_at_iteration(const CaseResult& r, std::uint64_t iteration) {
    for (const Checkpoint& c : r.headline_curve())
        if (c.iteration == iteration) return c.seconds;
    return NAN;
}

std::vector<const CaseResult*> ok_runs_of(const BenchReport& report, const std::string& name) {
    std::vector<const CaseResult*> out;
    for (const CaseResult& r : report.cases)
        if (r.ok() && case_name(r) == name) out.push_back(&r);
    return out;
}

void cases_table(const BenchReport& report, std::ostream& md) {
    md << "| case | backend | points | K | iterations run | optimizer s | CPU s | it/s | set-up s "
          "| headline | final | goal | s to goal | peak RSS MB | working MB | GPU MB | x sort "
          "floor |\n"
       << "| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | --- | ---: | ---: | ---: "
          "| ---: | ---: | ---: | ---: |\n";
    for (const CaseResult& r : report.cases) {
        const BenchCase& c = *r.bench_case;
        if (!r.ok()) {
            md << "| " << c.name << " | " << r.backend << " | " << r.status << " ||||||||||||||\n";
            continue;
        }
        const auto curve = r.headline_curve();
        const double final_q = curve.empty() ? NAN : curve.back().headline;
        const bool goal_applies = r.text("headline") == c.measure;
        const double done = r.number("iterations_done"), planned = r.number("iterations_planned");
        std::string run_text = fmt("%.0f", done);
        if (done < planned) run_text += " of " + fmt("%.0f", planned) + " (time budget)";
        md << "| " << c.name << " | " << r.backend << " | " << fmt("%.0f", r.number("points"))
           << " | " << fmt("%.0f", r.number("projections")) << " | " << run_text << " | "
           << sig(r.number("seconds")) << " | " << sig(r.number("cpu_seconds")) << " | "
           << sig(done / r.number("seconds")) << " | " << sig(r.number("setup_seconds")) << " | "
           << r.text("headline") << " | " << sig(final_q) << " | "
           << (goal_applies ? sig(c.goal) : "-") << " | "
           << (goal_applies ? (std::isfinite(r.seconds_to(c.goal)) ? sig(r.seconds_to(c.goal))
                                                                   : "not reached")
                            : "-")
           << " | " << mb(r.number("peak_rss_bytes")) << " | "
           << mb(r.number("peak_rss_bytes") - r.number("rss_before_bytes")) << " | "
           << mb(r.number("device_bytes")) << " | " << fmt("%.2f", times_floor(r)) << " |\n";
    }
}

void subsets_table(const BenchReport& report, std::ostream& md) {
    md << "| case | backend | subset | points | measures at the last checkpoint |\n| --- | --- | "
          "--- | ---: | --- |\n";
    for (const CaseResult& r : report.cases) {
        if (!r.ok() || r.curve.empty()) continue;
        const std::uint64_t last = r.curve.back().iteration;
        std::string subset, values;
        std::size_t points = 0;
        auto flush = [&] {
            if (!subset.empty())
                md << "| " << case_name(r) << " | " << r.backend << " | " << subset << " | "
                   << points << " | " << values << " |\n";
        };
        for (const CurvePoint& p : r.curve) {
            if (p.iteration != last) continue;
            if (p.subset != subset) {
                flush();
                subset = p.subset;
                points = p.points;
                values.clear();
            }
            values += (values.empty() ? "" : ", ") + p.measure + " " + sig(p.value);
        }
        flush();
    }
}

// Between this run's backends: the same iterations (equal work), and the quality every backend
// reached (equal quality: the worst of their best).
void backend_comparisons(const BenchReport& report, std::ostream& md) {
    md << "| case | backends | equal work: iterations | seconds | ratio | equal quality: headline "
          "| seconds | ratio |\n"
       << "| --- | --- | ---: | --- | ---: | ---: | --- | ---: |\n";
    int rows = 0;
    for (const BenchCase& c : bench_cases()) {
        const auto runs = ok_runs_of(report, c.name);
        if (runs.size() < 2) continue;
        std::uint64_t common = UINT64_MAX;
        double quality = -1;
        for (const CaseResult* r : runs) {
            const auto curve = r->headline_curve();
            common = std::min<std::uint64_t>(common, curve.empty() ? 0 : curve.back().iteration);
            quality = std::max(quality, r->best_headline());
        }
        std::string names, work, equal_q;
        double slowest_w = 0, fastest_w = INFINITY, slowest_q = 0, fastest_q = INFINITY;
        for (const CaseResult* r : runs) {
            const double w = seconds_at_iteration(*r, common), q = r->seconds_to(quality);
            names += (names.empty() ? "" : " / ") + r->backend;
            work += (work.empty() ? "" : " / ") + sig(w);
            equal_q += (equal_q.empty() ? "" : " / ") + sig(q);
            slowest_w = std::max(slowest_w, w), fastest_w = std::min(fastest_w, w);
            slowest_q = std::max(slowest_q, q), fastest_q = std::min(fastest_q, q);
        }
        md << "| " << c.name << " | " << names << " | " << common << " | " << work << " | "
           << fmt("%.1f", slowest_w / fastest_w) << " | " << sig(quality) << " | " << equal_q
           << " | " << fmt("%.1f", fastest_q > 0 ? slowest_q / fastest_q : NAN) << " |\n";
        ++rows;
    }
    if (!rows) md << "| (one backend ran: nothing to compare) ||||||||\n";
}

// Quoted figures of other programs against this run, where the work or the quality is the same.
void quoted_comparisons(const BenchReport& report, std::ostream& md) {
    md << "| case | quoted figure | its iterations x K | its s | its headline | backend | ours at "
          "equal work s | ours at equal quality s | its s / ours | source |\n"
       << "| --- | --- | --- | ---: | ---: | --- | ---: | ---: | --- | --- |\n";
    for (const BenchCase& c : bench_cases())
        for (const QuotedFigure& q : c.quoted) {
            const auto runs = ok_runs_of(report, c.name);
            for (const CaseResult* r : runs) {
                const bool same_k = q.projections > 0 &&
                                    q.projections == static_cast<int>(r->number("projections"));
                const double at_work =
                    same_k ? seconds_at_iteration(*r, static_cast<std::uint64_t>(q.iterations))
                           : NAN;
                const bool same_measure = r->text("headline") == c.measure;
                const double at_quality =
                    same_measure && std::isfinite(q.quality) ? r->seconds_to(q.quality) : NAN;
                std::string ratio;
                if (std::isfinite(q.seconds) && std::isfinite(at_work))
                    ratio += fmt("%.0f", q.seconds / at_work) + " (work)";
                if (std::isfinite(q.seconds) && std::isfinite(at_quality))
                    ratio += (ratio.empty() ? "" : ", ") + fmt("%.0f", q.seconds / at_quality) +
                             " (quality)";
                md << "| " << c.name << " | " << q.label << " | "
                   << (q.iterations ? std::to_string(q.iterations) : "?") << " x "
                   << (q.projections ? std::to_string(q.projections) : "?") << " | "
                   << sig(q.seconds) << " | " << sig(q.quality) << " | " << r->backend << " | "
                   << sig(at_work) << " | " << sig(at_quality) << " | "
                   << (ratio.empty() ? "-" : ratio) << " | " << q.source << " |\n";
            }
        }
}

void sweeps_table(const BenchReport& report, std::ostream& md) {
    md << "| sweep | backend | target | n | classes | dim | s / iteration | CPU s / iteration | "
          "mean kept set | ns per kept point and projection | working MB | bytes per point per dim "
          "| GPU MB |\n"
       << "| --- | --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: "
          "|\n";
    for (const SweepResult& s : report.sweeps) {
        const SweepPoint& p = s.point;
        md << "| " << p.sweep << " | " << s.backend << " | " << p.target << " | " << p.n << " | "
           << p.classes << " | " << p.dim << " | ";
        if (s.status != "ok") {
            md << s.status << " |||||||\n";
            continue;
        }
        const double spi = s.number("seconds_per_iteration"), kept = s.number("mean_kept");
        md << sig(spi) << " | " << sig(s.number("cpu_seconds_per_iteration")) << " | "
           << fmt("%.0f", kept) << " | " << sig(1e9 * spi / (kept * p.projections)) << " | "
           << mb(s.working_bytes()) << " | "
           << fmt("%.1f", s.working_bytes() / (double(p.n) * p.dim)) << " | "
           << mb(s.number("device_bytes")) << " |\n";
    }
}

}  // namespace

void write_csv_files(const BenchReport& report, const std::string& dir) {
    write_file_atomically(dir + "/curves.csv", [&](std::ostream& out) {
        out << "case,backend,iteration,seconds,subset,points,measure,value\n";
        for (const CaseResult& r : report.cases)
            for (const CurvePoint& p : r.curve)
                out << case_name(r) << "," << r.backend << "," << p.iteration << ","
                    << csv_number(p.seconds) << "," << p.subset << "," << p.points << ","
                    << p.measure << "," << csv_number(p.value) << "\n";
    });
    write_file_atomically(dir + "/runs.csv", [&](std::ostream& out) {
        out << "case,backend,status,source,points,dim,projections,iterations_planned,iterations_"
               "done,seconds,"
               "cpu_seconds,iterations_per_second,setup_seconds,headline,final_headline,goal,"
               "seconds_to_goal,peak_rss_bytes,"
               "working_bytes,device_bytes,seconds_unsegmented,floor_seconds_per_iteration,times_"
               "floor,description\n";
        for (const CaseResult& r : report.cases) {
            const BenchCase& c = *r.bench_case;
            const auto curve = r.headline_curve();
            const bool goal_applies = r.text("headline") == c.measure;
            out << c.name << "," << r.backend << "," << csv_text(r.status) << ","
                << r.text("source") << "," << csv_number(r.number("points")) << ","
                << csv_number(r.number("dim")) << "," << csv_number(r.number("projections")) << ","
                << csv_number(r.number("iterations_planned")) << ","
                << csv_number(r.number("iterations_done")) << "," << csv_number(r.number("seconds"))
                << "," << csv_number(r.number("cpu_seconds")) << ","
                << csv_number(r.number("iterations_done") / r.number("seconds")) << ","
                << csv_number(r.number("setup_seconds")) << "," << r.text("headline") << ","
                << csv_number(curve.empty() ? NAN : curve.back().headline) << ","
                << csv_number(goal_applies ? c.goal : NAN) << ","
                << csv_number(goal_applies ? r.seconds_to(c.goal) : NAN) << ","
                << csv_number(r.number("peak_rss_bytes")) << ","
                << csv_number(r.number("peak_rss_bytes") - r.number("rss_before_bytes")) << ","
                << csv_number(r.number("device_bytes")) << ","
                << csv_number(r.number("seconds_unsegmented")) << ","
                << csv_number(r.number("floor_seconds_per_iteration")) << ","
                << csv_number(times_floor(r)) << "," << csv_text(r.text("description")) << "\n";
        }
    });
    write_file_atomically(dir + "/quoted.csv", [&](std::ostream& out) {
        out << "case,measure,label,seconds,quality,iterations,projections,source\n";
        if (report.quick) return;  // the quick mode's shrunk scenes are not the quoted ones
        for (const BenchCase& c : bench_cases())
            for (const QuotedFigure& q : c.quoted)
                out << c.name << "," << c.measure << "," << csv_text(q.label) << ","
                    << csv_number(q.seconds) << "," << csv_number(q.quality) << "," << q.iterations
                    << "," << q.projections << "," << csv_text(q.source) << "\n";
    });
    write_file_atomically(dir + "/sweeps.csv", [&](std::ostream& out) {
        out << "sweep,backend,target,n,classes,dim,projections,status,seconds_per_iteration,"
               "cpu_seconds_per_iteration,iterations_timed,"
               "mean_kept,working_bytes,bytes_per_point_per_dim,peak_rss_bytes,device_bytes\n";
        for (const SweepResult& s : report.sweeps) {
            const SweepPoint& p = s.point;
            out << p.sweep << "," << s.backend << "," << p.target << "," << p.n << "," << p.classes
                << "," << p.dim << "," << p.projections << "," << csv_text(s.status) << ","
                << csv_number(s.number("seconds_per_iteration")) << ","
                << csv_number(s.number("cpu_seconds_per_iteration")) << ","
                << csv_number(s.number("iterations_timed")) << ","
                << csv_number(s.number("mean_kept")) << "," << csv_number(s.working_bytes()) << ","
                << csv_number(s.working_bytes() / (double(p.n) * p.dim)) << ","
                << csv_number(s.number("peak_rss_bytes")) << ","
                << csv_number(s.number("device_bytes")) << "\n";
        }
    });
}

std::string summary_markdown(const BenchReport& report) {
    std::ostringstream md;
    const Machine& m = report.machine;
    md << "# fsot bench: run time against error\n\n"
       << "- CPU: " << m.cpu << ", " << m.hardware_threads << " hardware threads; CPU runs use "
       << (report.threads > 0 ? std::to_string(report.threads) : "all") << "\n"
       << "- GPU: " << (m.gpu.empty() ? "none" : m.gpu) << "\n"
       << "- Load average (1, 5, 15 min): " << m.load_average << " at the start, "
       << report.load_at_end << " at the end (other jobs on the machine inflate the times)\n"
       << "- Date (UTC): " << m.date << "; wall time of the benchmark "
       << fmt("%.0f", report.wall_seconds) << " s\n"
       << "- Mode: "
       << (report.quick ? "quick (tiny runs that check the outputs; their times say nothing, so no "
                          "comparison is drawn)"
                        : "full")
       << "\n\n"
       << "Each case runs on each backend in a fresh process: set-up (construction and a "
          "2-iteration warm-up, then a "
          "reset to the seed's points), then the optimizer is timed in segments ending at "
          "log-spaced iterations, "
          "each ending when the work is finished (the GPU synchronised), with every subset's "
          "quality measured between "
          "segments, outside the timing. A case stops at its iterations or after the segment that "
          "passes the time "
          "budget. CPU s: the process's user and system time over the same segments, all threads "
          "(other jobs' load inflates it less than wall time). The headline is the worst subset's "
          "value of the case's measure (lfp: low-frequency power; "
          "sw2_sqrt_m: sliced W2 to the target times sqrt(m); error_power: error tiles), lower is "
          "better. "
          "Peak RSS is the process's during the optimizer's phases (not the measures'); working = "
          "peak less what "
          "the process held before the optimizer was made. x sort floor (GPU): seconds per "
          "iteration without "
          "checkpoint pauses over the time CUB needs to sort the iteration's K x E[m] keys on the "
          "same card.\n\n"
       << "## Cases\n\n";
    cases_table(report, md);
    md << "\n## Quality by subset at the end\n\n";
    subsets_table(report, md);
    if (!report.quick) {
        md << "\n## Backends side by side\n\nEqual work: optimizer seconds to the same iteration; "
              "equal quality: "
              "seconds to the worst of the backends' best headline. Ratio: slowest over "
              "fastest.\n\n";
        backend_comparisons(report, md);
        md << "\n## Against quoted figures\n\nFigures of other programs are quoted, not measured "
              "in this run: "
              "their machine, load and date differ (the source column says where and how they were "
              "measured). "
              "Equal work: our seconds at their iteration count with their projections per "
              "iteration; equal "
              "quality: our seconds to their headline value.\n\n";
        quoted_comparisons(report, md);
    }
    if (!report.sweeps.empty()) {
        md << "\n## Scaling sweeps\n\nK = 64 projections per iteration, 1 warm-up iteration, then "
              "whole iterations "
              "for at least a second (one where the warm-up took more than 5 s). Classes: class 0 "
              "is the union (half the projections), the others equal "
              "slices of the index range (the other half). Exact: the closed-form projection of "
              "the uniform "
              "cube in every dimension; sampled: the uniform target given as an image (a 1 x 1 "
              "white one), so "
              "that it is sampled as images are; auto (dimension sweep): the optimizer's own "
              "choice. Working memory: peak resident memory of the run over what the process held "
              "before the optimizer was made.\n\n";
        sweeps_table(report, md);
    }
    md << "\n## Files\n\ncurves.csv (every checkpoint, subset and measure), runs.csv, quoted.csv, "
          "sweeps.csv";
    for (const std::string& p : report.plots) md << ", " << p;
    md << "\n";
    if (!report.plot_note.empty()) md << "\n" << report.plot_note << "\n";
    return md.str();
}

}  // namespace fsot::cli
