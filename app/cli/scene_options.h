#pragma once
#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "core/scene.h"

namespace fsot::cli {

// The scene a command works on (a file, a preset, or the default preset) and the flags that
// override it; shared by `run`, `bench` and `analyze`.
struct SceneOptions {
    std::string scene_path, preset;
    std::optional<long long> points, iterations, projections, seed, threads;
    std::optional<double> step_size;
    std::string backend;

    void add_to(CLI::App& cmd, bool with_positional = true);
    // Loads the scene and applies the overrides; throws an Error naming the flag on bad values.
    Scene resolve() const;
};

}  // namespace fsot::cli
