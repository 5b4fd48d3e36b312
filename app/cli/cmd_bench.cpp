#include "app/cli/commands.h"
#include "core/error.h"

namespace fsot::cli {

void add_bench_command(CLI::App& app) {
    auto* cmd = app.add_subcommand("bench", "Speed and quality benchmarks");
    cmd->callback([] { throw Error("fsot bench is not implemented yet"); });
}

}  // namespace fsot::cli
