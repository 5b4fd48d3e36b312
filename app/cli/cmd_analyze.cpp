#include "app/cli/commands.h"
#include "core/error.h"

namespace fsot::cli {

void add_analyze_command(CLI::App& app) {
    auto* cmd = app.add_subcommand("analyze", "Spectra, radial averages and error measures of a point set");
    cmd->callback([] { throw Error("fsot analyze is not implemented yet"); });
}

}  // namespace fsot::cli
