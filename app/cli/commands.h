#pragma once
#include <CLI/CLI.hpp>

namespace fsot::cli {

// Each subcommand lives in its own file and registers itself on the top-level app.
void add_run_command(CLI::App& app);
void add_presets_command(CLI::App& app);
void add_analyze_command(CLI::App& app);
void add_bench_command(CLI::App& app);
void add_stipple_command(CLI::App& app);  // cmd_stipple.cpp
void add_sample_command(CLI::App& app);

}  // namespace fsot::cli
