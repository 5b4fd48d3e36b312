// `fsot bench --quick`: the outputs are well formed and say what they should. The
// times of a quick run mean nothing; only the files and the runs' progress are checked.
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

#include "tests/catch.h"

namespace {

namespace fs = std::filesystem;

int run_cli(const std::string& args, std::string* err = nullptr) {
    const std::string err_path = "/tmp/fsot_bench_test_err_" + std::to_string(::getpid());
    const int raw = std::system(
        (std::string(FSOT_CLI) + " " + args + " 2>" + err_path + " >/dev/null").c_str());
    if (err) {
        std::ifstream in(err_path);
        std::stringstream ss;
        ss << in.rdbuf();
        *err = ss.str();
    }
    std::remove(err_path.c_str());
    return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
}

std::string read_text(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

// A CSV file as rows of column -> text.
std::vector<std::map<std::string, std::string>> read_csv(const fs::path& p,
                                                         std::vector<std::string>* header) {
    std::ifstream in(p);
    std::string line;
    std::getline(in, line);
    auto split = [](const std::string& s) {
        std::vector<std::string> f;
        std::stringstream ss(s);
        for (std::string part; std::getline(ss, part, ',');) f.push_back(part);
        if (!s.empty() && s.back() == ',') f.push_back("");
        return f;
    };
    *header = split(line);
    std::vector<std::map<std::string, std::string>> rows;
    while (std::getline(in, line)) {
        const auto f = split(line);
        REQUIRE(f.size() == header->size());
        std::map<std::string, std::string> row;
        for (std::size_t k = 0; k < f.size(); ++k) row[(*header)[k]] = f[k];
        rows.push_back(row);
    }
    return rows;
}

double number(const std::string& s) { return std::stod(s); }

bool has_matplotlib() {
    return std::system("/usr/bin/python3 -c 'import matplotlib' >/dev/null 2>&1") == 0;
}

}  // namespace

TEST_CASE("fsot bench --quick writes well-formed CSV and a summary without speed-ups") {
    const fs::path dir = "/tmp/fsot_bench_test_" + std::to_string(::getpid());
    fs::remove_all(dir);
    REQUIRE(run_cli("bench --quick --backend cpu --threads 2 --no-plots -o " + dir.string()) == 0);

    std::vector<std::string> header;
    const auto runs = read_csv(dir / "runs.csv", &header);
    REQUIRE(runs.size() == 7);  // every case, one backend
    int ran = 0;
    for (const auto& r : runs) {
        INFO(r.at("case") << ": " << r.at("status"));
        if (r.at("status").rfind("skipped", 0) == 0) continue;  // a case whose scene is not there
        REQUIRE(r.at("status") == "ok");
        ++ran;
        CHECK(r.at("backend") == "cpu");
        CHECK(number(r.at("iterations_done")) == 16);
        CHECK(number(r.at("seconds")) > 0);
        CHECK(number(r.at("peak_rss_bytes")) > 0);
        CHECK(number(r.at("working_bytes")) > 0);
    }
    CHECK(ran >= 6);

    // Every case's curve starts at iteration 0 and its headline improves over the 16 iterations.
    const auto curves = read_csv(dir / "curves.csv", &header);
    std::map<std::string, std::map<std::uint64_t, double>> worst;  // case -> iteration -> headline
    std::map<std::string, std::string> headline;
    for (const auto& r : runs) headline[r.at("case")] = r.at("headline");
    for (const auto& c : curves) {
        const double v = number(c.at("value"));
        CHECK(std::isfinite(v));
        CHECK(number(c.at("seconds")) >= 0);
        if (c.at("measure") != headline[c.at("case")]) continue;
        double& w = worst[c.at("case")][std::stoull(c.at("iteration"))];
        w = std::max(w, v);
    }
    CHECK(worst.size() == static_cast<std::size_t>(ran));
    for (const auto& [name, by_iteration] : worst) {
        INFO(name);
        REQUIRE(by_iteration.count(0) == 1);
        REQUIRE(by_iteration.count(16) == 1);
        CHECK(by_iteration.at(16) < by_iteration.at(0));
    }

    const auto sweeps = read_csv(dir / "sweeps.csv", &header);
    CHECK(sweeps.size() == 14);  // n, classes: 2 points x exact and sampled; dim: and auto
    for (const auto& s : sweeps) {
        REQUIRE(s.at("status") == "ok");
        CHECK(number(s.at("seconds_per_iteration")) > 0);
        CHECK(number(s.at("bytes_per_point_per_dim")) > 0);
    }
    read_csv(dir / "quoted.csv", &header);  // quick mode: the header alone
    CHECK(header.size() == 8);

    const std::string md = read_text(dir / "summary.md");
    CHECK(md.find("# fsot bench") != std::string::npos);
    CHECK(md.find("Load average") != std::string::npos);
    CHECK(md.find("Mode: quick") != std::string::npos);
    for (const char* word :
         {"faster", "speed-up", "Backends side by side", "Against quoted figures"})
        CHECK(md.find(word) == std::string::npos);

    CHECK(md.find("No plots (--no-plots)") != std::string::npos);
    fs::remove_all(dir);
}

TEST_CASE("fsot bench draws its plots where python3-matplotlib is") {
    if (!has_matplotlib()) {
        WARN("skipped: no /usr/bin/python3 with matplotlib");
        return;
    }
    const fs::path dir = "/tmp/fsot_bench_test_plots_" + std::to_string(::getpid());
    fs::remove_all(dir);
    // `fsot bench` finds tools/plot_bench.py in the source tree it was built from.
    REQUIRE(
        run_cli(
            "bench --quick --backend cpu --case two-class-1024 --sweep n --assets " FSOT_SOURCE_DIR
            "/assets -o " +
            dir.string()) == 0);
    const std::string md = read_text(dir / "summary.md");
    for (const char* png : {"case_two-class-1024.png", "sweep_n.png"}) {
        INFO(png);
        const std::string bytes = read_text(dir / png);
        REQUIRE(bytes.size() > 1000);
        CHECK(bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0);
        CHECK(md.find(png) != std::string::npos);
    }
    fs::remove_all(dir);
}

TEST_CASE("fsot bench refuses bad options in one line") {
    const std::string dir = "/tmp/fsot_bench_test_bad_" + std::to_string(::getpid());
    std::string err;
    CHECK(run_cli("bench --quick --case nope -o " + dir, &err) == 1);
    CHECK(err.rfind("fsot: error: --case: unknown case 'nope' (known: blue-noise-4096,", 0) == 0);
    CHECK(run_cli("bench --quick --backend gpu -o " + dir, &err) == 1);
    CHECK(err == "fsot: error: --backend: unknown backend 'gpu' (known: cpu, cuda, all)\n");
    CHECK(run_cli("bench --quick --sweep size -o " + dir, &err) == 1);
    CHECK(err == "fsot: error: --sweep: unknown sweep 'size' (known: n, classes, dim)\n");
    CHECK(run_cli("bench --quick", &err) == 1);
    CHECK(err == "fsot: error: bench: -o DIR is required (the folder for the results)\n");
    CHECK(!fs::exists(dir));
}

// docs/bench.md "Memory": the CPU optimizer's working memory (peak resident growth of a sweep
// child, one warm-up and one timed iteration) at 262,144 2D points on 2 threads, bounded rule.
// The goal is 64 bytes a point and dimension for the exact target (measured 61.7; 90 before
// the one accumulator, the implicit member list and the 1-byte back-off counts) and the sampled
// one (a one-pixel image: no pool, projections shared by the threads; measured 57.8, 133.8 with
// the pool of 3 n d doubles and the threads' own samples).
TEST_CASE("the CPU optimizer's working memory at 262144 2D points on 2 threads") {
    for (auto [target, limit] : {std::pair<const char*, double>{"exact", 64}, {"sampled", 64}}) {
        const std::string out = "/tmp/fsot_bench_memory_" + std::to_string(::getpid()) + ".csv";
        REQUIRE(run_cli(std::string("bench --quick --threads 2 --child-backend cpu --child-sweep "
                                    "n:") +
                        target + ":262144:1:2:64 --child-out " + out) == 0);
        std::map<std::string, double> values;
        std::ifstream in(out);
        for (std::string line; std::getline(in, line);) {
            const std::size_t a = line.find(','), b = line.find(',', a + 1);
            if (line.compare(0, a, "sweep") == 0 && b != std::string::npos &&
                line.compare(a + 1, b - a - 1, "description") != 0)
                values[line.substr(a + 1, b - a - 1)] = number(line.substr(b + 1));
        }
        std::remove(out.c_str());
        REQUIRE(values.count("peak_rss_bytes") == 1);
        REQUIRE(values.count("rss_before_bytes") == 1);
        const double per_point_and_dim =
            (values["peak_rss_bytes"] - values["rss_before_bytes"]) / (262144.0 * 2);
        INFO(target << ": " << per_point_and_dim << " bytes a point and dimension");
        CHECK(per_point_and_dim > 16);  // the positions and the accumulator at least
        CHECK(per_point_and_dim <= limit);
    }
}
