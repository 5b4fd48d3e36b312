#include "app/cli/scene_options.h"

#include <cstdio>

#include "core/error.h"
#include "core/presets.h"
#include "core/scene_json.h"

namespace fsot::cli {

void SceneOptions::add_to(CLI::App& cmd, bool with_positional) {
    if (with_positional)
        cmd.add_option("scene", scene_path,
                       "Scene file (JSON); default: the built-in default scene");
    cmd.add_option("--preset", preset, "Built-in scene (see `fsot presets`)");
    cmd.add_option("--points", points, "Override the point count");
    cmd.add_option("--iterations", iterations, "Override the iteration count");
    cmd.add_option("--projections", projections, "Override the projections per iteration (K)");
    cmd.add_option("--step-size", step_size, "Override the step size");
    cmd.add_option("--seed", seed, "Override the seed");
    cmd.add_option("--threads", threads, "Override the CPU thread count (0 = all)");
    cmd.add_option("--backend", backend, "cpu, cuda or auto");
}

Scene SceneOptions::resolve() const {
    if (!scene_path.empty() && !preset.empty())
        throw Error("give a scene file or --preset, not both");
    Scene s = !scene_path.empty() ? load_scene(scene_path)
                                  : make_preset(preset.empty() ? default_preset_name() : preset);
    auto flag = [](const char* name, long long v, long long lo, long long hi) {
        if (v < lo || v > hi)
            throw Error(std::string(name) + ": " + std::to_string(v) + " is out of range (" +
                        std::to_string(lo) + " to " + std::to_string(hi) + ")");
        return v;
    };
    if (points) {
        if (s.points.coordinate == ClassCoordinate::Pixel)
            throw Error(
                "--points: a pixel-coordinate scene's count is tile * tile * spp; edit the scene "
                "instead");
        s.points.count = static_cast<std::size_t>(flag("--points", *points, 1, kMaxPoints));
    }
    if (iterations)
        s.optimizer.iterations =
            static_cast<int>(flag("--iterations", *iterations, 0, kMaxIterations));
    if (projections)
        s.optimizer.projections =
            static_cast<int>(flag("--projections", *projections, 1, kMaxProjections));
    if (seed) s.optimizer.seed = static_cast<std::uint64_t>(flag("--seed", *seed, 0, kMaxSeed));
    if (threads)
        s.optimizer.threads = static_cast<int>(flag("--threads", *threads, 0, kMaxThreads));
    if (step_size) {
        if (!(*step_size > 0 && *step_size <= kMaxStepSize)) {
            char text[96];
            std::snprintf(text, sizeof text, "--step-size: %g is out of range (0, %g]", *step_size,
                          kMaxStepSize);
            throw Error(text);
        }
        s.optimizer.step_size = *step_size;
    }
    if (!backend.empty()) {
        try {
            s.optimizer.backend = backend_from_string(backend);
        } catch (const Error& e) { throw Error(std::string("--backend: ") + e.what()); }
    }
    s.validate();
    return s;
}

}  // namespace fsot::cli
