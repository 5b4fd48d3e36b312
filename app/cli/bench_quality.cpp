#include "app/cli/bench_quality.h"

#include <cmath>
#include <limits>

#include "app/backend/backend.h"
#include "core/analysis/point_measures.h"
#include "core/analysis/power_spectrum.h"
#include "core/analysis/scene_loss.h"
#include "core/analysis/sliced_wasserstein.h"
#include "core/analysis/subset.h"
#include "core/analysis/subset_analysis.h"
// Error tiles are measured by the error-image power of core/analysis/error_tile.h where the
// build has it (another branch adds it); until then by their points' low-frequency power.
#if __has_include("core/analysis/error_tile.h")
#include "core/analysis/error_tile.h"
#define FSOT_BENCH_ERROR_TILES 1
#endif

namespace fsot::cli {
namespace {

std::vector<SubsetSpec> subset_specs(const Scene& scene, const std::string& kind) {
    if (kind != "prefixes") return default_subsets(scene);
    std::vector<SubsetSpec> out;
    for (std::size_t div : {16, 8, 4, 2, 1})
        if (scene.points.count / div >= 2)
            out.push_back(SubsetSpec::prefix(scene.points.count / div));
    return out;
}

// Spectrum radius just past 0.5 sqrt(m): all that low_frequency_power() reads.
SpectrumOptions lfp_options(std::size_t m) {
    SpectrumOptions o;
    o.radius = static_cast<int>(std::ceil(0.5 * std::sqrt(double(m)))) + 1;
    return o;
}

}  // namespace

CaseQuality::CaseQuality(const Scene& scene, const std::string& subsets, bool quick,
                         bool gpu_spectra)
    : scene_(scene), quick_(quick), gpu_spectra_(gpu_spectra) {
    bool images = false;
    for (const SubsetSpec& spec : subset_specs(scene, subsets)) {
        Subset s;
        s.label = spec.label();
        s.index = select_subset(scene, spec);
        // A subclass (or the union of a one-class scene) of an image target: sliced W2 to it.
        const bool one_class_union =
            spec.kind == SubsetSpec::Kind::All && scene.classes.size() == 1;
        if (!subset_target_is_uniform(scene, spec) &&
            (spec.kind == SubsetSpec::Kind::Subclass || one_class_union)) {
            const std::size_t samples =
                quick ? 8192 : std::max<std::size_t>(1 << 16, 16 * s.index.size());
            s.image_target = std::make_unique<ProjectedTarget>(
                class_target(scene, one_class_union ? 0 : spec.class_index, samples));
            images = true;
        }
        subsets_.push_back(std::move(s));
    }
    headline_ = images ? "sw2_sqrt_m" : "lfp";
#ifdef FSOT_BENCH_ERROR_TILES
    if (scene.points.coordinate == ClassCoordinate::Pixel) {
        tile_ = true;
        headline_ = "error_power";
    }
#endif
}

CaseQuality::~CaseQuality() = default;

std::vector<SubsetMeasure> CaseQuality::measure(const PointSet& points) const {
    std::vector<SubsetMeasure> out;
#ifdef FSOT_BENCH_ERROR_TILES
    if (tile_) {
        ErrorTileOptions o;
        if (quick_) o.integrands = 16;
        const ErrorTileQuality q = error_tile_quality(scene_, points, o);
        out.push_back({"all", points.size(), "error_power", q.low_frequency_power});
        out.push_back({"all", points.size(), "perceived_rms", q.perceived_rms});
    }
#endif
    const bool torus = scene_.domain.boundary == Boundary::Toroidal;
    SlicedWassersteinOptions sw;
    sw.toroidal = torus;
    sw.directions = quick_ ? 32 : 256;
    for (const Subset& s : subsets_) {
        const PointSet kept = gather(points, s.index);
        const std::size_t m = kept.size();
        auto add = [&](const char* name, double v) { out.push_back({s.label, m, name, v}); };
        if (s.image_target) {
            const double sw2 = std::sqrt(sliced_wasserstein_squared(kept, *s.image_target, sw));
            add("sw2", sw2);
            add("sw2_sqrt_m", sw2 * std::sqrt(double(m)));
        } else if (kept.dim >= 2 && m >= 2) {
            const SpectrumOptions so = lfp_options(m);
            add("lfp", low_frequency_power(gpu_spectra_ ? power_spectrum_on_best_device(kept, so)
                                                        : power_spectrum(kept, so)));
        }
        if (m >= 2 && kept.dim >= 1) {
            const NearestNeighbour nn = nearest_neighbour_distance(kept, torus);
            add("nn_min", nn.min);
            add("nn_mean", nn.mean);
        }
    }
    return out;
}

double CaseQuality::worst(const std::vector<SubsetMeasure>& values, const std::string& measure) {
    double w = std::numeric_limits<double>::quiet_NaN();
    for (const SubsetMeasure& v : values)
        if (v.measure == measure && std::isfinite(v.value) && (std::isnan(w) || v.value > w))
            w = v.value;
    return w;
}

}  // namespace fsot::cli
