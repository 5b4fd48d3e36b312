#include <cstdio>

#include "app/cli/commands.h"
#include "core/presets.h"

namespace fsot::cli {

void add_presets_command(CLI::App& app) {
    auto* cmd = app.add_subcommand("presets", "List the built-in scenes");
    cmd->callback([] {
        for (const auto& p : list_presets()) std::printf("%-14s %s\n", p.name.c_str(), p.description.c_str());
    });
}

}  // namespace fsot::cli
