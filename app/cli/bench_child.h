#pragma once
// Runs `fsot bench` parts in child processes of this program: each measured run gets a fresh
// process, so its peak memory is its own and a failure ends only that run.
#include <cstddef>
#include <string>
#include <vector>

namespace fsot::cli {

struct ChildResult {
    int exit_code = -1;             // -1: killed by a signal or not started
    std::string output;             // what the child wrote to its --child-out file
    std::string last_error;         // the last line the child wrote to stderr
    std::size_t max_rss_bytes = 0;  // the child's peak resident memory (getrusage)
};

// Runs this program with `args` plus "--child-out FILE", waits, and collects the result.
ChildResult run_child(const std::vector<std::string>& args);

}  // namespace fsot::cli
