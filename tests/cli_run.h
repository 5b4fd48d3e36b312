#pragma once
// Runs the fsot CLI built with the tests (FSOT_CLI) and returns its exit status and stderr.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

namespace fsot::test {

struct CliResult {
    int status;
    std::string err;
};

inline CliResult run_cli(const std::string& args) {
    const std::string err_path = "/tmp/fsot_cli_err_" + std::to_string(::getpid());
    const std::string cmd = std::string(FSOT_CLI) + " " + args + " 2>" + err_path + " >/dev/null";
    const int raw = std::system(cmd.c_str());
    std::stringstream err;
    err << std::ifstream(err_path).rdbuf();
    std::remove(err_path.c_str());
    return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, err.str()};
}

}  // namespace fsot::test
