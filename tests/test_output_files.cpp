// Output files: checked before the work, written through links, all or nothing, and never a
// temporary file left behind, not even when a signal ends the process.
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/point_io.h"
#include "tests/catch.h"

namespace fs = std::filesystem;
using namespace fsot;

namespace {

struct Result {
    int status;
    std::string err;
    double seconds;
};

Result run_cli(const std::string& args, const std::string& prefix = "") {
    std::string err_path = "/tmp/fsot_out_err_" + std::to_string(::getpid());
    std::string cmd =
        prefix + std::string(FSOT_CLI) + " " + args + " 2>" + err_path + " >/dev/null";
    auto t0 = std::chrono::steady_clock::now();
    int raw = std::system(cmd.c_str());
    double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::ifstream in(err_path);
    std::stringstream ss;
    ss << in.rdbuf();
    std::remove(err_path.c_str());
    return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, ss.str(), seconds};
}

// A fresh folder for one test.
struct Folder {
    fs::path path;
    explicit Folder(const std::string& name)
        : path(fs::temp_directory_path() /
               ("fsot_out_" + std::to_string(::getpid()) + "_" + name)) {
        fs::remove_all(path);
        fs::create_directories(path);
    }
    ~Folder() { fs::remove_all(path); }
    std::string operator/(const std::string& name) const { return (path / name).string(); }
    std::vector<std::string> names() const {
        std::vector<std::string> v;
        for (const auto& e : fs::directory_iterator(path))
            v.push_back(e.path().filename().string());
        std::sort(v.begin(), v.end());
        return v;
    }
};

std::string read_all(const std::string& path) {
    std::ifstream in(path);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

// A run long enough that doing its work before an output check fails would show.
const char* kLongRun = "run --preset two-class --iterations 1000000 -q";

}  // namespace

TEST_CASE("output paths are checked before the work, with the system's reason") {
    Folder dir("checks");
    Result r = run_cli(std::string(kLongRun) + " -o /nonexistent-folder/x.txt");
    CHECK(r.status == 1);
    CHECK(r.err ==
          "fsot: error: -o /nonexistent-folder/x.txt: cannot write in '/nonexistent-folder': No "
          "such file or directory\n");
    CHECK(r.seconds < 30);  // the million iterations were not run first

    fs::create_directory(dir / "folder.txt");
    r = run_cli(std::string(kLongRun) + " -o " + (dir / "folder.txt"));
    CHECK(r.err == "fsot: error: -o " + (dir / "folder.txt") + ": is a folder\n");

    // /sys takes no new files, not even from root
    r = run_cli(std::string(kLongRun) + " -o /sys/fsot_points.txt");
    CHECK(r.status == 1);
    CHECK(r.err.find("fsot: error: -o /sys/fsot_points.txt: cannot write in '/sys': ") == 0);

    r = run_cli(std::string(kLongRun) + " -o " + (dir / "p.txt") +
                " --log /nonexistent-folder/log.csv");
    CHECK(r.err ==
          "fsot: error: --log /nonexistent-folder/log.csv: cannot write in '/nonexistent-folder': "
          "No such file or directory\n");
    CHECK(!fs::exists(dir / "p.txt"));  // an unwritable --log leaves no points behind
}

TEST_CASE("output: -o and --log naming one file are refused, however they are spelled") {
    Folder dir("same");
    std::ofstream(dir / "a.csv") << "keep me\n";
    ::symlink((dir / "a.csv").c_str(), (dir / "alias.csv").c_str());
    for (const std::string& log :
         {dir / "a.csv", dir.path.string() + "/../" + dir.path.filename().string() + "/a.csv",
          dir / "alias.csv"}) {
        Result r = run_cli("run --preset two-class --iterations 4 -q -o " + (dir / "a.csv") +
                           " --log " + log);
        INFO(log);
        CHECK(r.status == 1);
        CHECK(r.err ==
              "fsot: error: -o " + (dir / "a.csv") + " and --log " + log + " name the same file\n");
        CHECK(read_all(dir / "a.csv") == "keep me\n");
    }
    CHECK(!same_output_file(dir / "a.csv", dir / "b.csv"));
}

TEST_CASE("output: -o through a symbolic link writes the link's target and keeps the link") {
    Folder dir("link");
    ::symlink("target.txt", (dir / "link.txt").c_str());  // dangling: the target is made
    Result r = run_cli("run --preset two-class --iterations 2 --projections 4 -q -o " +
                       (dir / "link.txt"));
    REQUIRE(r.status == 0);
    struct stat info {};
    REQUIRE(::lstat((dir / "link.txt").c_str(), &info) == 0);
    CHECK(S_ISLNK(info.st_mode));
    CHECK(read_points(dir / "target.txt").size() == 1024);
    // an existing target keeps its permissions
    ::chmod((dir / "target.txt").c_str(), 0640);
    r = run_cli("run --preset two-class --iterations 2 --projections 4 --points 100 -q -o " +
                (dir / "link.txt"));
    REQUIRE(r.status == 0);
    REQUIRE(::stat((dir / "target.txt").c_str(), &info) == 0);
    CHECK((info.st_mode & 0777) == 0640);
    CHECK(read_points(dir / "target.txt").size() == 100);
    CHECK(dir.names() == std::vector<std::string>{"link.txt", "target.txt"});
}

TEST_CASE("staged files: one failing output leaves the others' targets untouched") {
    Folder dir("staged");
    std::ofstream(dir / "points.txt") << "old\n";
    {
        StagedFile points(dir / "points.txt", [](std::ostream& out) { out << "new\n"; });
        CHECK_THROWS_WITH(
            StagedFile(dir / "log.csv", [](std::ostream&) { throw Error("the log failed"); }),
            "the log failed");
        // not committed: destroyed here
    }
    CHECK(read_all(dir / "points.txt") == "old\n");
    CHECK(dir.names() == std::vector<std::string>{"points.txt"});
    CHECK_THROWS_WITH(
        write_file_atomically("/nonexistent-folder/x.txt", [](std::ostream& out) { out << 1; }),
        "cannot write '/nonexistent-folder/x.txt': No such file or directory");
}

TEST_CASE("a signal during a write removes the temporary file and keeps the old one") {
    for (int sig : {SIGINT, SIGTERM}) {
        Folder dir("signal" + std::to_string(sig));
        std::ofstream(dir / "out.txt") << "old\n";
        std::fflush(nullptr);
        const pid_t child = ::fork();
        REQUIRE(child >= 0);
        if (child == 0) {
            // a plain program's dispositions, not the test framework's handlers
            std::signal(SIGINT, SIG_DFL);
            std::signal(SIGTERM, SIG_DFL);
            write_file_atomically(dir / "out.txt", [&](std::ostream& out) {
                out << std::string(1 << 20, 'x');
                out.flush();
                ::raise(sig);  // ended here, mid-write, as by Ctrl-C or kill
            });
            ::_exit(0);
        }
        int status = 0;
        REQUIRE(::waitpid(child, &status, 0) == child);
        INFO("signal " << sig);
        CHECK(WIFSIGNALED(status));
        CHECK(WTERMSIG(status) == sig);
        CHECK(read_all(dir / "out.txt") == "old\n");
        CHECK(dir.names() == std::vector<std::string>{"out.txt"});
    }
}

TEST_CASE("threads the system cannot start are an error naming the count, not a hang or an abort") {
    Result r =
        run_cli("run --preset two-class --iterations 4 -q --threads 257 -o /tmp/fsot_never.txt");
    CHECK(r.err == "fsot: error: --threads: 257 is out of range (0 to 256)\n");
    // 256 threads need 2 GiB of stacks: more than 1 GiB of address space allows
    r = run_cli("run --preset two-class --iterations 4 -q --threads 256 -o /tmp/fsot_never.txt",
                "ulimit -v 1000000; ");
    CHECK(r.status == 1);
    CHECK(r.err.find("fsot: error: cannot start 256 threads (the system allowed ") == 0);
    CHECK(r.err.find("); ask for fewer with --threads or optimizer.threads\n") !=
          std::string::npos);
    CHECK(!std::ifstream("/tmp/fsot_never.txt").good());
}

TEST_CASE(
    "fsot stipple: every output checked before the work, written all or none, never the image") {
    Folder dir("stipple");
    const std::string image = dir / "photo.png";
    fs::copy_file(FSOT_SOURCE_DIR "/assets/images/camera.png", image);
    const std::string original = read_all(image);
    // a run long enough that doing the work before a check would show
    const std::string run = "stipple " + image + " --points 256 --iterations 1000000 -q";
    // a regression fails rather than hangs: the million iterations are stopped after a minute
    const auto run_cli = [](const std::string& args) { return ::run_cli(args, "timeout 60 "); };
    Result r = run_cli(run + " -o " + (dir / "a.png") + " -o /nonexistent-folder/b.txt");
    CHECK(r.status == 1);
    CHECK(r.err ==
          "fsot: error: -o /nonexistent-folder/b.txt: cannot write in '/nonexistent-folder': No "
          "such file or directory\n");
    CHECK(r.seconds < 30);
    r = run_cli(run + " -o " + (dir / "a.png") + " --scene-out /nonexistent-folder/s.json");
    CHECK(r.err.find("fsot: error: --scene-out /nonexistent-folder/s.json: cannot write in") == 0);
    r = run_cli(run + " -o " + (dir / "a.png") + " --density-out /nonexistent-folder/d.pfm");
    CHECK(r.err.find("fsot: error: --density-out /nonexistent-folder/d.pfm: cannot write in") == 0);
    fs::create_directory(dir / "folder.png");
    r = run_cli(run + " -o " + (dir / "folder.png"));
    CHECK(r.err == "fsot: error: -o " + (dir / "folder.png") + ": is a folder\n");
    // options read after the run used to fail only once it was done
    r = run_cli(run + " -o " + (dir / "a.png") + " --dot-size abc");
    CHECK(r.err == "fsot: error: --dot-size: 'abc' is not a number\n");
    r = run_cli(run + " -o " + (dir / "a.png") + " --start fast");
    CHECK(r.err == "fsot: error: --start: 'fast' must be density or noise\n");
    // the image itself is never an output, however it is spelled
    r = run_cli(run + " -o " + image);
    CHECK(r.err == "fsot: error: -o " + image + ": is the image being stippled\n");
    const std::string dotted = dir.path.string() + "/./photo.png";
    r = run_cli(run + " -o " + (dir / "a.svg") + " --density-out " + dotted);
    CHECK(r.err == "fsot: error: --density-out " + dotted + ": is the image being stippled\n");
    // two outputs naming one file (the second not yet there)
    r = run_cli(run + " -o " + (dir / "a.txt") + " -o " + dir.path.string() + "/./a.txt");
    CHECK(r.err.find("name the same file") != std::string::npos);
    CHECK(r.seconds < 30);
    CHECK(read_all(image) == original);
    CHECK(dir.names() == std::vector<std::string>{"folder.png", "photo.png"});

    // a run that writes: every output appears at once, no temporary file stays
    r = run_cli("stipple " + image + " --points 256 --iterations 2 -q -o " + (dir / "a.png") +
                " -o " + (dir / "a.csv") + " --scene-out " + (dir / "a.json") + " --density-out " +
                (dir / "d.pfm"));
    REQUIRE(r.status == 0);
    CHECK(dir.names() ==
          std::vector<std::string>{"a.csv", "a.json", "a.png", "d.pfm", "folder.png", "photo.png"});
    CHECK(read_points(dir / "a.csv").size() == 256);
    // the scene names the image relative to its own folder, not the temporary file's name
    CHECK(read_all(dir / "a.json").find("\"path\": \"photo.png\"") != std::string::npos);
}
