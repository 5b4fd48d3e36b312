#include <cstdio>
#include <memory>
#include <string>

#include "app/cli/commands.h"
#include "core/presets.h"
#include "core/scene_json.h"

namespace fsot::cli {

void add_presets_command(CLI::App& app) {
    auto* cmd =
        app.add_subcommand("presets", "List the built-in scenes, or print one (--show NAME)");
    auto show = std::make_shared<std::string>();
    cmd->add_option("--show", *show, "Print this preset's scene file (JSON, every key filled in)");
    cmd->callback([show] {
        if (!show->empty()) {
            std::fputs(scene_text(make_preset(*show)).c_str(), stdout);
            return;
        }
        for (const auto& p : list_presets())
            std::printf("%-20s %s\n", p.name.c_str(), p.description.c_str());
    });
}

}  // namespace fsot::cli
