// `fsot sample`: the peers that optimised sets are compared with (paper Fig. 14), written in the
// point formats of `fsot run`: white noise and Owen-scrambled Sobol.
#include <memory>

#include "app/cli/commands.h"
#include "core/analysis/owen_sobol.h"
#include "core/error.h"
#include "core/point_io.h"
#include "core/scene.h"

namespace fsot::cli {
namespace {

struct SampleOptions {
    std::string kind, output;
    long long points = 1024, dimension = 2, seed = 133742;
};

void sample(const SampleOptions& opt) {
    if (opt.points < 1 || opt.points > (1ll << 31))
        throw Error("--points: " + std::to_string(opt.points) +
                    " is out of range (1 to 2147483648)");
    if (opt.dimension < 1 || opt.dimension > kMaxDimension)
        throw Error("--dimension: " + std::to_string(opt.dimension) + " is out of range (1 to 8)");
    if (opt.seed < 0) throw Error("--seed: must be >= 0");
    point_format_from_path(opt.output);  // a bad extension fails before the work
    const std::size_t n = static_cast<std::size_t>(opt.points);
    const int d = static_cast<int>(opt.dimension);
    PointSet p;
    if (opt.kind == "white")
        p = white_noise(n, d, static_cast<unsigned long long>(opt.seed));
    else if (opt.kind == "sobol")
        p = owen_scrambled_sobol(n, d, static_cast<std::uint64_t>(opt.seed));
    else
        throw Error("unknown sampler '" + opt.kind + "' (known: white, sobol)");
    Scene scene;  // class coordinates of the CSV format: one index class
    scene.domain.dim = d;
    scene.points.count = n;
    write_points(opt.output, p, scene);
}

}  // namespace

void add_sample_command(CLI::App& app) {
    auto opt = std::make_shared<SampleOptions>();
    auto* cmd =
        app.add_subcommand("sample", "Write a peer point set: white noise or Owen-scrambled Sobol");
    cmd->add_option("kind", opt->kind, "white or sobol (Owen-scrambled, Gray-code order)")
        ->required();
    cmd->add_option("--points", opt->points, "Number of points (default 1024)");
    cmd->add_option("--dimension", opt->dimension, "Dimension, 1 to 8 (default 2)");
    cmd->add_option("--seed", opt->seed, "Seed (default 133742)");
    cmd->add_option("-o,--output", opt->output, "Point file to write (.txt, .csv, .npy, .bin)")
        ->required();
    cmd->callback([opt] { sample(*opt); });
}

}  // namespace fsot::cli
