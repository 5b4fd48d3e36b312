#include "core/analysis/subset_analysis.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include "core/analysis/discrepancy.h"
#include "core/analysis/face_rows.h"
#include "core/analysis/point_measures.h"
#include "core/analysis/scene_loss.h"
#include "core/analysis/spectral_peak.h"
#include "core/error.h"

namespace fsot {
namespace {

constexpr double kNotApplicable = std::numeric_limits<double>::quiet_NaN();

void check_realisations(const Scene& scene, const std::vector<PointSet>& realisations) {
    if (realisations.empty()) throw Error("analysis: no point sets");
    for (std::size_t r = 0; r < realisations.size(); ++r) {
        if (realisations[r].size() != scene.points.count || realisations[r].dim != scene.domain.dim)
            throw Error("analysis: point set " + std::to_string(r + 1) + " has " +
                        std::to_string(realisations[r].size()) + " points of dimension " +
                        std::to_string(realisations[r].dim) + ", the scene " +
                        std::to_string(scene.points.count) + " of dimension " +
                        std::to_string(scene.domain.dim));
    }
}

// Running means of the per-realisation scalars.
struct Means {
    double nn_min = 0, nn_mean = 0, sw2 = 0, wraparound = 0, centred = 0, gaussian = 0,
           heaviside = 0, face_rows = 0;
};

void add_realisation(const Scene& scene, const PointSet& points, const ProjectedTarget* target,
                     bool uniform, const AnalysisSettings& settings, double weight, Means& means) {
    const bool toroidal = scene.domain.boundary == Boundary::Toroidal;
    if (points.size() >= 2 && points.dim >= 2) {
        const NearestNeighbour nn = nearest_neighbour_distance(points, toroidal);
        means.nn_min += weight * nn.min;
        means.nn_mean += weight * nn.mean;
    } else {
        means.nn_min = means.nn_mean = kNotApplicable;
    }
    if (target) {
        SlicedWassersteinOptions sliced = settings.sliced;
        sliced.toroidal = toroidal;
        means.sw2 += weight * std::sqrt(sliced_wasserstein_squared(points, *target, sliced));
    } else {
        means.sw2 = kNotApplicable;
    }
    if (uniform) {
        const IntegrationError e = integration_error(points, settings.integration);
        means.gaussian += weight * e.gaussian_mse;
        means.heaviside += weight * e.heaviside_mse;
    } else {
        means.gaussian = means.heaviside = kNotApplicable;
    }
    // Rows along the faces: only where there are faces, and only against a uniform target (the
    // spacing near a face is the target's there).
    if (uniform && !toroidal && points.size() >= 16)
        means.face_rows += weight * face_rows(points);
    else
        means.face_rows = kNotApplicable;
    if (uniform && points.size() <= settings.max_discrepancy_points) {
        means.wraparound += weight * wraparound_l2_discrepancy(points);
        means.centred += weight * centred_l2_discrepancy(points);
    } else {
        means.wraparound = means.centred = kNotApplicable;
    }
}

// The subset's target for SW2: its class's target for a subclass (and for the union of a
// one-class scene), the common uniform target for other subsets; none (SW2 not applicable) for
// other subsets of non-uniform scenes.
std::unique_ptr<ProjectedTarget> subset_target(const Scene& scene, const SubsetSpec& subset,
                                               std::size_t m, const AnalysisSettings& settings) {
    const bool single_class_union =
        subset.kind == SubsetSpec::Kind::All && scene.classes.size() == 1;
    if (subset.kind == SubsetSpec::Kind::Subclass || single_class_union) {
        const std::size_t samples = std::max(settings.min_target_samples, 16 * m);
        const int t = single_class_union ? 0 : subset.class_index;
        return std::make_unique<ProjectedTarget>(class_target(scene, t, samples));
    }
    if (!subset_target_is_uniform(scene, subset)) return nullptr;
    return std::make_unique<ProjectedTarget>(ProjectedTarget::uniform(scene.domain.dim));
}

}  // namespace

bool subset_target_is_uniform(const Scene& scene, const SubsetSpec& subset) {
    if (subset.kind == SubsetSpec::Kind::Subclass)
        return scene.classes.at(subset.class_index).target.is_uniform();
    for (const ClassSpec& c : scene.classes)
        if (!c.target.is_uniform()) return false;
    return true;
}

SubsetAnalysis analyze_subset(const Scene& scene, const std::vector<PointSet>& realisations,
                              const SubsetSpec& subset, const AnalysisSettings& settings) {
    check_realisations(scene, realisations);
    const std::vector<std::size_t> indices = select_subset(scene, subset);
    if (indices.empty()) throw Error("subset " + subset.label() + ": selects no points");
    SubsetAnalysis out;
    std::vector<PowerSpectrum> spectra;
    Means means;
    const double weight = 1.0 / static_cast<double>(realisations.size());
    const auto target = subset_target(scene, subset, indices.size(), settings);
    const bool uniform = subset_target_is_uniform(scene, subset);
    for (const PointSet& points : realisations) {
        const PointSet kept = gather(points, indices);
        if (kept.dim >= 2)
            spectra.push_back(settings.spectrum_function
                                  ? settings.spectrum_function(kept, settings.spectrum)
                                  : power_spectrum(kept, settings.spectrum));
        add_realisation(scene, kept, target.get(), uniform, settings, weight, means);
    }
    SubsetSummary& s = out.summary;
    s.label = subset.label();
    s.points = indices.size();
    s.realisations = realisations.size();
    s.low_frequency_power = s.spectral_peak = kNotApplicable;
    if (!spectra.empty()) {
        out.spectrum = average_spectra(spectra);
        out.radial = radial_average(out.spectrum);
        s.radius = out.spectrum.radius;
        const double limit = 0.5 * std::sqrt(static_cast<double>(s.points));
        if (s.points >= 5 && limit <= s.radius + 0.5)
            s.low_frequency_power = low_frequency_power(out.spectrum);
        if (s.points >= 5 && limit <= s.radius) s.spectral_peak = spectral_peak(out.spectrum);
    }
    s.face_rows = means.face_rows;
    s.nn_min = means.nn_min;
    s.nn_mean = means.nn_mean;
    s.sw2 = means.sw2;
    s.wraparound_l2 = means.wraparound;
    s.centred_l2 = means.centred;
    s.gaussian_mse = means.gaussian;
    s.heaviside_mse = means.heaviside;
    return out;
}

ProgressiveError progressive_error(const std::vector<PointSet>& realisations,
                                   const IntegrationOptions& options) {
    if (realisations.empty()) throw Error("progressive error: no point sets");
    ProgressiveError mean;
    const double weight = 1.0 / static_cast<double>(realisations.size());
    for (const PointSet& points : realisations) {
        const ProgressiveError e = progressive_integration_error(points, options);
        if (mean.gaussian_mse.empty()) {
            mean.gaussian_mse.assign(e.gaussian_mse.size(), 0.0);
            mean.heaviside_mse.assign(e.heaviside_mse.size(), 0.0);
        }
        if (e.gaussian_mse.size() != mean.gaussian_mse.size())
            throw Error("progressive error: the point sets differ in size");
        for (std::size_t k = 0; k < e.gaussian_mse.size(); ++k) {
            mean.gaussian_mse[k] += weight * e.gaussian_mse[k];
            mean.heaviside_mse[k] += weight * e.heaviside_mse[k];
        }
    }
    return mean;
}

}  // namespace fsot
