#include <cstdio>
#include <exception>

#include "app/cli/commands.h"
#include "core/error.h"

int main(int argc, char** argv) {
    CLI::App app{"fsot: multi-class blue-noise point sets by filtered sliced optimal transport"};
    app.require_subcommand(0, 1);
    fsot::cli::add_run_command(app);
    fsot::cli::add_presets_command(app);
    fsot::cli::add_analyze_command(app);
    fsot::cli::add_bench_command(app);
    fsot::cli::add_stipple_command(app);
    fsot::cli::add_sample_command(app);
    try {
        app.parse(argc, argv);
        // `fsot` alone runs the embedded default scene.
        if (app.get_subcommands().empty()) {
            char* args[] = {argv[0], const_cast<char*>("run")};
            app.parse(2, args);
        }
    } catch (const CLI::ParseError& e) { return app.exit(e); } catch (const fsot::Error& e) {
        std::fprintf(stderr, "fsot: error: %s\n", e.what());
        return 1;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "fsot: internal error: %s\n", e.what());
        return 2;
    }
    return 0;
}
