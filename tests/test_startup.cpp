// A run loads only what it needs (docs/bench.md, "Start-up"): no OpenImageIO unless an
// image is read, no cuBLAS unless a GPU spectrum is taken, no CUDA library at all on the CPU
// backend. Checked through the dynamic linker's own account of the files it opens.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "tests/catch.h"

namespace {

// What the dynamic linker reports opening (LD_DEBUG=files) while `fsot ARGS` runs.
std::string loaded_files(const std::string& args) {
    const std::string log = "/tmp/fsot_startup_" + std::to_string(::getpid());
    const std::string cmd =
        "LD_DEBUG=files " + std::string(FSOT_CLI) + " " + args + " >/dev/null 2>" + log;
    const int raw = std::system(cmd.c_str());
    REQUIRE(WIFEXITED(raw));
    REQUIRE(WEXITSTATUS(raw) == 0);
    std::ifstream in(log);
    std::stringstream ss;
    ss << in.rdbuf();
    std::remove(log.c_str());
    std::string files;  // the "file=NAME" entries only
    std::istringstream lines(ss.str());
    for (std::string line; std::getline(lines, line);) {
        const std::size_t at = line.find("file=");
        if (at != std::string::npos) files += line.substr(at, line.find(' ', at) - at) + "\n";
    }
    return files;
}

}  // namespace

TEST_CASE("a CPU run loads no CUDA library and no OpenImageIO") {
    const std::string out = "/tmp/fsot_startup_points_" + std::to_string(::getpid()) + ".txt";
    const std::string files =
        loaded_files("run --preset two-class --iterations 1 --backend cpu -q -o " + out);
    INFO(files);
    CHECK(files.find("libstdc++") != std::string::npos);  // the account is there
    CHECK(files.find("libcuda") == std::string::npos);
    CHECK(files.find("libcublas") == std::string::npos);
    CHECK(files.find("OpenImageIO") == std::string::npos);
    CHECK(files.find("libfsot_image_oiio") == std::string::npos);
    std::remove(out.c_str());
}

TEST_CASE("backend auto asks the driver library at most, and reads images only when asked") {
    const std::string out = "/tmp/fsot_startup_points_" + std::to_string(::getpid()) + ".txt";
    const std::string files =
        loaded_files("run --preset two-class --iterations 1 --backend auto -q -o " + out);
    INFO(files);
    CHECK(files.find("libcublas") == std::string::npos);  // only GPU spectra load cuBLAS
    CHECK(files.find("OpenImageIO") == std::string::npos);
    std::remove(out.c_str());
}
