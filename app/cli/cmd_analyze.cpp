#include <cstdio>
#include <filesystem>
#include <memory>

#include "app/backend/backend.h"
#include "app/cli/commands.h"
#include "app/cli/scene_options.h"
#include "core/analysis/analysis_files.h"
#include "core/analysis/error_tile_files.h"
#include "core/analysis/scene_loss.h"
#include "core/analysis/subset_analysis.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/error_tile_scene.h"
#include "core/point_io.h"

namespace fsot::cli {
namespace {

struct AnalyzeOptions {
    SceneOptions scene;
    std::vector<std::string> point_files, subclasses, ranges;
    std::vector<std::size_t> prefixes;
    std::string output_dir, tone = "log", image, device = "auto";
    int radius = 0, directions = 256, integrands = 256;
    bool keep_dc = false, no_progressive = false, quiet = false;
    bool integrands_given = false;  // else error tiles take ErrorTileOptions' default
};

// Without --scene or --preset, a point file stands alone: one uniform class over all its points.
Scene standalone_scene(const PointSet& points) {
    Scene s;
    s.name = "point set";
    s.domain.dim = points.dim;
    s.points.count = points.size();
    ClassSpec all;
    all.name = "all";
    all.function = ClassFunction::box(0, 1);
    s.classes.push_back(all);
    s.validate();
    return s;
}

// The subsets to analyse, each checked against the scene before any work is done.
std::vector<SubsetSpec> requested_subsets(const AnalyzeOptions& opt, const Scene& scene) {
    if (opt.subclasses.empty() && opt.ranges.empty() && opt.prefixes.empty())
        return default_subsets(scene);
    std::vector<SubsetSpec> out = {SubsetSpec::all()};
    for (const auto& text : opt.subclasses) out.push_back(parse_subclass(scene, text));
    for (const auto& text : opt.ranges) out.push_back(parse_index_range(text));
    for (std::size_t k : opt.prefixes) out.push_back(SubsetSpec::prefix(k));
    for (const SubsetSpec& s : out)
        if (select_subset(scene, s).empty())
            throw Error("subset " + s.label() + ": selects no points");
    return out;
}

ToneMap tone_from(const std::string& name) {
    try {
        return tone_map_from_string(name);
    } catch (const Error& e) { throw Error(std::string("--tone: ") + e.what()); }
}

std::string image_extension(const AnalyzeOptions& opt) {
    if (opt.image == "none") return "";
    if (opt.image == "png" && !png_supported())
        throw Error("--image png: this build has no OpenImageIO (use --image pgm)");
    if (opt.image == "png" || opt.image == "pgm") return opt.image;
    if (!opt.image.empty())
        throw Error("--image: unknown format '" + opt.image + "' (known: png, pgm, none)");
    return png_supported() ? "png" : "pgm";
}

AnalysisSettings settings_from(const AnalyzeOptions& opt) {
    if (opt.radius < 0 || opt.radius > kMaxSpectrumRadius)
        throw Error("--radius: must be 0 (automatic) to " + std::to_string(kMaxSpectrumRadius));
    if (opt.directions < 1 || opt.directions > 1 << 16)
        throw Error("--directions: must be 1 to 65536");
    if (opt.integrands < 1 || opt.integrands > 1 << 16)
        throw Error("--integrands: must be 1 to 65536");
    AnalysisSettings s;
    s.spectrum.radius = opt.radius;
    s.spectrum.remove_dc = !opt.keep_dc;
    s.sliced.directions = opt.directions;
    s.integration.integrands = opt.integrands;
    return s;
}

void make_output_dir(const std::string& dir) {
    std::error_code ec;
    if (std::filesystem::exists(dir, ec) && !std::filesystem::is_directory(dir, ec))
        throw Error("-o " + dir + ": is not a folder");
    std::filesystem::create_directories(dir, ec);
    if (ec) throw Error("-o " + dir + ": cannot create the output folder: " + ec.message());
    if (!std::filesystem::is_directory(dir, ec))
        throw Error("-o " + dir + ": cannot create the output folder");
    // an existing folder must take files too (a read-only one failed after the analysis)
    check_output_path(dir + "/summary.csv", "-o");
}

// The optimizer's own loss, averaged over the realisations (index-coordinate scenes).
std::vector<std::string> scene_notes(const Scene& scene, const std::vector<PointSet>& realisations,
                                     const AnalysisSettings& settings) {
    if (scene.points.coordinate != ClassCoordinate::Index) return {};
    std::vector<ProjectedTarget> targets;
    DensityImageCache images;  // an image that several classes share read once
    for (std::size_t t = 0; t < scene.classes.size(); ++t)
        targets.push_back(
            class_target(scene, static_cast<int>(t), settings.min_target_samples, &images));
    SlicedWassersteinOptions sliced = settings.sliced;
    sliced.toroidal = scene.domain.boundary == Boundary::Toroidal;
    double loss = 0;
    for (const PointSet& points : realisations)
        loss += scene_sliced_loss(scene, points, targets, sliced) /
                static_cast<double>(realisations.size());
    char line[160];
    std::snprintf(line, sizeof line,
                  "Scene loss (paper eq. 7, subclasses mass-scaled, %d directions): %.6g",
                  sliced.directions, loss);
    return {line};
}

// Pixel scenes: the error images of random integrands rendered with the tile (docs/analysis.md).
void analyze_error_tile(const AnalyzeOptions& opt, const Scene& scene,
                        const std::vector<PointSet>& realisations, const ToneMapOptions& tone,
                        const std::string& extension) {
    ErrorTileOptions options;
    if (opt.integrands_given) options.integrands = opt.integrands;
    std::vector<ErrorTileQuality> tiles;
    for (const PointSet& points : realisations)
        tiles.push_back(error_tile_quality(scene, points, options));
    const ErrorTileQuality q = average_error_tiles(tiles);
    write_error_tile_files(opt.output_dir, q, realisations.size(), options.low_frequency_cutoff,
                           tone, extension);
    if (!opt.quiet)
        std::fprintf(stderr,
                     "error tile: low-frequency error power %.4g of white noise (gaussian %.4g, "
                     "heaviside %.4g), "
                     "DC %.3g, perceived RMS %.4g\n",
                     q.low_frequency_power, q.gaussian.low_frequency_power,
                     q.heaviside.low_frequency_power, q.dc_power, q.perceived_rms);
}

void analyze(const AnalyzeOptions& opt) {
    const bool standalone = opt.scene.scene_path.empty() && opt.scene.preset.empty();
    const Scene scene =
        standalone ? standalone_scene(read_points(opt.point_files.front())) : opt.scene.resolve();
    ToneMapOptions tone;
    tone.mode = tone_from(opt.tone);
    AnalysisSettings settings = settings_from(opt);
    std::string spectra_on;
    settings.spectrum_function = spectrum_function(opt.device, scene.points.count, &spectra_on);
    const std::string extension = image_extension(opt);
    std::vector<PointSet> realisations;
    for (const auto& file : opt.point_files) {
        realisations.push_back(read_points(file, scene.domain.dim));
        if (realisations.back().size() != scene.points.count)
            throw Error(file + ": " + std::to_string(realisations.back().size()) +
                        " points, the scene has " + std::to_string(scene.points.count) +
                        " (--points changes a preset's count)");
    }
    const std::vector<SubsetSpec> subsets = requested_subsets(opt, scene);
    make_output_dir(opt.output_dir);

    std::vector<SubsetSummary> rows;
    for (const SubsetSpec& subset : subsets) {
        const SubsetAnalysis a = analyze_subset(scene, realisations, subset, settings);
        write_subset_files(opt.output_dir, a, tone, extension);
        rows.push_back(a.summary);
        if (!opt.quiet)
            std::fprintf(stderr, "%s: %zu points, low-frequency power %.4g, nn min %.3g\n",
                         a.summary.label.c_str(), a.summary.points, a.summary.low_frequency_power,
                         a.summary.nn_min);
    }
    const std::string title = "fsot analyze: " + (scene.name.empty() ? "scene" : scene.name) +
                              ", " + std::to_string(realisations.size()) + " realisation(s) of " +
                              std::to_string(scene.points.count) + " points";
    write_summary(opt.output_dir, rows, title, scene_notes(scene, realisations, settings));
    if (is_error_tile(scene)) analyze_error_tile(opt, scene, realisations, tone, extension);
    if (!opt.no_progressive && subset_target_is_uniform(scene, SubsetSpec::all()))
        write_progressive_csv(opt.output_dir,
                              progressive_error(realisations, settings.integration));
    if (!opt.quiet)
        std::fprintf(stderr, "wrote %s/summary.md (spectra on the %s)\n", opt.output_dir.c_str(),
                     spectra_on == "cuda" ? "GPU" : "CPU");
}

}  // namespace

void add_analyze_command(CLI::App& app) {
    auto opt = std::make_shared<AnalyzeOptions>();
    auto* cmd = app.add_subcommand(
        "analyze",
        "Spectra, radial averages and error measures of point sets, per subset (docs/analysis.md)");
    // Not "points": newer CLI11 (the GPU machine's) refuses a positional named like --points.
    cmd->add_option("point-files", opt->point_files,
                    "Point files: realisations of one scene, averaged")
        ->required();
    cmd->add_option("--scene", opt->scene.scene_path, "Scene file (JSON) the points were made for");
    opt->scene.add_to(*cmd, false);
    cmd->add_option("--subclass", opt->subclasses,
                    "Subclass CLASS:Z (index or name, threshold), repeatable");
    cmd->add_option("--prefix", opt->prefixes, "Prefix of the first K points, repeatable");
    cmd->add_option("--range", opt->ranges, "Index range BEGIN:END, repeatable");
    cmd->add_option("-o,--output", opt->output_dir, "Output folder (created if missing)")
        ->required();
    cmd->add_option("--radius", opt->radius, "Spectrum radius R (0: 4 sqrt(m), 16 to 512)");
    cmd->add_flag("--keep-dc", opt->keep_dc, "Keep P(0) = m in the spectrum");
    cmd->add_option("--device", opt->device,
                    "Spectra on: auto (the GPU from 65536 points when present), cpu or cuda");
    cmd->add_option("--tone", opt->tone, "Spectrum image tone map: log or sqrt");
    cmd->add_option("--image", opt->image,
                    "Spectrum image format: png, pgm or none (default png when available)");
    cmd->add_option("--directions", opt->directions,
                    "Directions of the sliced Wasserstein distance");
    auto* integrands =
        cmd->add_option("--integrands", opt->integrands,
                        "Random integrands per family (integration error: 256; error tiles: 1024)");
    cmd->add_flag("--no-progressive", opt->no_progressive, "Skip progressive_error.csv");
    cmd->add_flag("-q,--quiet", opt->quiet, "Print nothing but errors");
    cmd->callback([opt, integrands] {
        opt->integrands_given = integrands->count() > 0;
        analyze(*opt);
    });
}

}  // namespace fsot::cli
