// `fsot bench`: run time against error on every backend, side by side (docs/bench.md). The parent
// process runs each case and sweep point in a child process of this program and writes CSV,
// PNG plots (tools/plot_bench.py) and summary.md into the output folder.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "app/backend/backend.h"
#include "app/cli/bench_case_run.h"
#include "app/cli/bench_cases.h"
#include "app/cli/bench_child.h"
#include "app/cli/bench_machine.h"
#include "app/cli/bench_results.h"
#include "app/cli/bench_sweep.h"
#include "app/cli/commands.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/module_loader.h"

namespace fsot::cli {
namespace {

namespace fs = std::filesystem;

struct BenchOptions {
    std::string output;
    std::string backend = "all";
    std::vector<std::string> cases;   // empty: all
    std::vector<std::string> sweeps;  // empty: n, classes, dim
    bool quick = false;
    double budget = -1;  // seconds per case and backend; -1: 120 (quick: 2)
    int threads = 0;
    std::string assets;
    bool plots = true;
    // Child runs (hidden): one case or sweep point, results to child_out.
    std::string child_case, child_sweep, child_backend, child_out;
};

// Where the project's files are: the current folder (a source tree), an installed tree
// (PREFIX/share/fsot from PREFIX/bin), else the source tree this was built from.
std::string project_file(const std::string& name) {
    for (const std::string& dir :
         {std::string("."), program_folder() + "../share/fsot", std::string(FSOT_SOURCE_DIR)})
        if (fs::exists(dir + "/" + name)) return dir + "/" + name;
    return "";
}

std::string assets_dir(const BenchOptions& o) {
    if (!o.assets.empty()) return o.assets;
    const std::string found = project_file("assets/scenes");
    return found.empty() ? FSOT_SOURCE_DIR "/assets"
                         : found.substr(0, found.size() - std::string("/scenes").size());
}

std::vector<std::string> backends(const std::string& choice) {
    if (choice == "cpu") return {"cpu"};
    const bool gpu = cuda_available();
    if (choice == "cuda") {
        if (!gpu)
            throw Error(
                "--backend cuda: no CUDA device is present or this build has no CUDA backend");
        return {"cuda"};
    }
    if (choice == "all")
        return gpu ? std::vector<std::string>{"cpu", "cuda"} : std::vector<std::string>{"cpu"};
    throw Error("--backend: unknown backend '" + choice + "' (known: cpu, cuda, all)");
}

std::vector<std::string> common_child_args(const BenchOptions& o) {
    std::vector<std::string> a = {"bench", "--threads", std::to_string(o.threads), "--assets",
                                  assets_dir(o)};
    if (o.quick) a.push_back("--quick");
    return a;
}

void parse_case_output(const std::string& text, CaseResult& r) {
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) {
        std::vector<std::string> f;
        std::stringstream ls(line);
        for (std::string part; std::getline(ls, part, ',');) f.push_back(part);
        if (f.size() == 7 && f[0] == "curve") {
            r.curve.push_back({std::stoull(f[1]), std::stod(f[2]), f[3], std::stoull(f[4]), f[5],
                               std::stod(f[6])});
        } else if (f.size() >= 3 && f[0] == "run") {
            std::string value = f[2];
            for (std::size_t k = 3; k < f.size(); ++k) value += ";" + f[k];
            r.run[f[1]] = value;
        }
    }
}

std::string failure(const ChildResult& c) {
    return "failed: " +
           (c.last_error.empty() ? "exit code " + std::to_string(c.exit_code) : c.last_error);
}

CaseResult run_case_child(const BenchOptions& o, const BenchCase& c, const std::string& backend,
                          double budget) {
    CaseResult r;
    r.bench_case = &c;
    r.backend = backend;
    try {
        resolve_case(c, assets_dir(o), o.quick, nullptr);
    } catch (const Error& e) {
        r.status = std::string("skipped: ") + e.what();
        return r;
    }
    std::vector<std::string> args = common_child_args(o);
    for (const std::string& a :
         {std::string("--child-case"), c.name, std::string("--child-backend"), backend,
          std::string("--budget"), std::to_string(budget)})
        args.push_back(a);
    const ChildResult child = run_child(args);
    r.child_max_rss = child.max_rss_bytes;
    if (child.exit_code != 0)
        r.status = failure(child);
    else
        parse_case_output(child.output, r);
    return r;
}

SweepResult run_sweep_child(const BenchOptions& o, const SweepPoint& p,
                            const std::string& backend) {
    SweepResult r;
    r.point = p;
    r.backend = backend;
    std::vector<std::string> args = common_child_args(o);
    for (const std::string& a :
         {std::string("--child-sweep"), p.to_text(), std::string("--child-backend"), backend})
        args.push_back(a);
    const ChildResult child = run_child(args);
    r.child_max_rss = child.max_rss_bytes;
    if (child.exit_code != 0) {
        r.status = failure(child);
        return r;
    }
    std::istringstream in(child.output);
    for (std::string line; std::getline(in, line);) {
        const std::size_t a = line.find(','), b = line.find(',', a + 1);
        if (a != std::string::npos && b != std::string::npos && line.compare(0, a, "sweep") == 0)
            r.values[line.substr(a + 1, b - a - 1)] = line.substr(b + 1);
    }
    return r;
}

// PNG plots by tools/plot_bench.py (python3-matplotlib), where the script and Python are.
void draw_plots(const BenchOptions& o, BenchReport& report) {
    const std::string script = project_file("tools/plot_bench.py");
    const std::string python = fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
    if (script.empty()) {
        report.plot_note =
            "No plots: tools/plot_bench.py was not found (run it on this folder where it is).";
        return;
    }
    const std::string log = o.output + "/plots.log";
    const std::string command =
        "'" + python + "' '" + script + "' '" + o.output + "' > '" + log + "' 2>&1";
    if (std::system(command.c_str()) != 0) {
        report.plot_note = "No plots: `" + python + " " + script +
                           "` failed (see plots.log; it needs "
                           "python3-matplotlib): run it on this folder where it works.";
        return;
    }
    std::remove(log.c_str());
    for (const auto& e : fs::directory_iterator(o.output))
        if (e.path().extension() == ".png") report.plots.push_back(e.path().filename().string());
    std::sort(report.plots.begin(), report.plots.end());
}

void say(const std::string& line) {
    std::printf("%s\n", line.c_str());
    std::fflush(stdout);
}

void bench(const BenchOptions& o) {
    if (!o.child_case.empty() || !o.child_sweep.empty()) {
        map_large_allocations();
        std::ofstream out(o.child_out);
        if (!out) throw Error("bench: cannot write '" + o.child_out + "'");
        if (!o.child_case.empty())
            run_case({o.child_case, o.child_backend, assets_dir(o), o.budget, o.threads, o.quick},
                     out);
        else
            run_sweep_point(SweepPoint::from_text(o.child_sweep), o.child_backend, o.threads,
                            o.quick, out);
        return;
    }
    if (o.output.empty()) throw Error("bench: -o DIR is required (the folder for the results)");
    const auto t0 = std::chrono::steady_clock::now();
    const std::vector<std::string> used = backends(o.backend);
    std::vector<const BenchCase*> cases;
    if (o.cases.empty())
        for (const BenchCase& c : bench_cases()) cases.push_back(&c);
    for (const std::string& name : o.cases)
        if (name != "none") cases.push_back(&bench_case(name));
    std::vector<SweepPoint> points;
    for (const std::string& s :
         o.sweeps.empty() ? std::vector<std::string>{"n", "classes", "dim"} : o.sweeps)
        if (s != "none")
            for (const SweepPoint& p : sweep_points(s, o.quick)) points.push_back(p);
    std::error_code ec;
    fs::create_directories(o.output, ec);
    if (!fs::is_directory(o.output)) throw Error("-o: cannot make the folder '" + o.output + "'");

    BenchReport report;
    report.machine = describe_machine();
    report.quick = o.quick;
    report.threads = o.threads;
    const double budget = o.budget > 0 ? o.budget : o.quick ? 2.0 : 120.0;
    say("fsot bench: " + report.machine.cpu +
        (report.machine.gpu.empty() ? "" : ", " + report.machine.gpu) + "; load average " +
        report.machine.load_average);
    char buf[256];
    for (const BenchCase* c : cases)
        for (const std::string& b : used) {
            CaseResult r = run_case_child(o, *c, b, budget);
            if (r.ok()) {
                const auto curve = r.headline_curve();
                std::snprintf(buf, sizeof buf, "  %-18s %-4s %6.0f it. in %8.3f s, %s %.4g",
                              c->name.c_str(), b.c_str(), r.number("iterations_done"),
                              r.number("seconds"), r.text("headline").c_str(),
                              curve.empty() ? NAN : curve.back().headline);
                say(buf);
            } else {
                say("  " + c->name + " " + b + ": " + r.status);
            }
            report.cases.push_back(std::move(r));
        }
    for (const SweepPoint& p : points)
        for (const std::string& b : used) {
            SweepResult r = run_sweep_child(o, p, b);
            std::snprintf(buf, sizeof buf,
                          "  sweep %-7s %-4s %-7s n %7zu classes %4d dim %d: ", p.sweep.c_str(),
                          b.c_str(), p.target.c_str(), p.n, p.classes, p.dim);
            say(buf + (r.status == "ok"
                           ? std::to_string(r.number("seconds_per_iteration")) + " s/it."
                           : r.status));
            report.sweeps.push_back(std::move(r));
        }
    report.load_at_end = load_average();
    report.wall_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    write_csv_files(report, o.output);
    if (o.plots)
        draw_plots(o, report);
    else
        report.plot_note = "No plots (--no-plots): run tools/plot_bench.py on this folder.";
    const std::string md = summary_markdown(report);
    write_file_atomically(o.output + "/summary.md", [&](std::ostream& out) { out << md; });
    say("wrote " + o.output + "/summary.md");
}

}  // namespace

void add_bench_command(CLI::App& app) {
    auto opt = std::make_shared<BenchOptions>();
    auto* cmd = app.add_subcommand(
        "bench", "Run time against error of every backend, with curves and scaling sweeps");
    cmd->add_option("-o,--output", opt->output, "Folder for the results (CSV, PNG, summary.md)");
    cmd->add_option("--backend", opt->backend, "cpu, cuda or all (default: every available one)");
    cmd->add_option("--case", opt->cases,
                    "Cases to run, or none (default: all; see docs/bench.md)");
    cmd->add_option("--sweep", opt->sweeps, "Sweeps: n, classes, dim or none (default: all three)");
    cmd->add_flag("--quick", opt->quick,
                  "Tiny runs that check the outputs (seconds; no comparisons)");
    cmd->add_option("--budget", opt->budget,
                    "Optimizer seconds per case and backend (default 120; quick 2)");
    cmd->add_option("--threads", opt->threads, "CPU threads (default: all)")
        ->check(CLI::NonNegativeNumber);
    cmd->add_option("--assets", opt->assets,
                    "The assets folder (default: ./assets, else the source tree's)");
    cmd->add_flag("!--no-plots", opt->plots, "Do not run tools/plot_bench.py");
    for (auto* hidden : {cmd->add_option("--child-case", opt->child_case),
                         cmd->add_option("--child-sweep", opt->child_sweep),
                         cmd->add_option("--child-backend", opt->child_backend),
                         cmd->add_option("--child-out", opt->child_out)})
        hidden->group("");
    cmd->callback([opt] { bench(*opt); });
}

}  // namespace fsot::cli
