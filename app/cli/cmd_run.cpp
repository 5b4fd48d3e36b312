#include "app/cli/commands.h"
#include "core/error.h"

namespace fsot::cli {

void add_run_command(CLI::App& app) {
    auto* cmd = app.add_subcommand("run", "Optimise a point set for a scene");
    cmd->callback([] { throw Error("fsot run is not implemented yet"); });
}

}  // namespace fsot::cli
