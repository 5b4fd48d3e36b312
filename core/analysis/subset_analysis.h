#pragma once
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "core/analysis/integration_error.h"
#include "core/analysis/power_spectrum.h"
#include "core/analysis/sliced_wasserstein.h"
#include "core/analysis/subset.h"
#include "core/point_set.h"
#include "core/scene.h"

namespace fsot {

// What `fsot analyze` computes for each subset.
struct AnalysisSettings {
    SpectrumOptions spectrum;
    // How spectra are computed: power_spectrum() on the CPU unless set (the CLI passes the GPU's
    // when one is present: app/backend/backend.h). Same contract either way.
    std::function<PowerSpectrum(const PointSet&, const SpectrumOptions&)> spectrum_function;
    SlicedWassersteinOptions sliced;  // `toroidal` is taken from the scene
    IntegrationOptions integration;
    std::size_t max_discrepancy_points = 16384;  // O(m^2): above this, discrepancies are skipped
    std::size_t min_target_samples = 1 << 16;    // image targets: max(this, 16 m) samples for SW2
};

// Every scalar measure of one subset, averaged over the realisations (low-frequency power from
// the averaged spectrum). A measure that does not apply is NaN: too few points, a non-uniform
// target (discrepancy, integration error, face rows; SW2 for subsets other than subclasses and
// the union of a one-class scene), a toroidal domain (face rows), or a subset
// above max_discrepancy_points (discrepancies).
struct SubsetSummary {
    std::string label;
    std::size_t points = 0, realisations = 0;
    int radius = 0;
    static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
    double low_frequency_power = kNaN, spectral_peak = kNaN, face_rows = kNaN, nn_min = kNaN,
           nn_mean = kNaN, sw2 = kNaN, wraparound_l2 = kNaN, centred_l2 = kNaN, gaussian_mse = kNaN,
           heaviside_mse = kNaN;
};

struct SubsetAnalysis {
    SubsetSummary summary;
    PowerSpectrum spectrum;  // Bartlett average over the realisations
    RadialAverage radial;
};

// Throws an Error when a realisation does not have the scene's point count or dimension.
SubsetAnalysis analyze_subset(const Scene& scene, const std::vector<PointSet>& realisations,
                              const SubsetSpec& subset, const AnalysisSettings& settings);

// True when the subset's target is the uniform cube (all classes' targets for non-subclasses).
bool subset_target_is_uniform(const Scene& scene, const SubsetSpec& subset);

// The progressive integration-error curve of the whole set in index order, averaged over the
// realisations, at prefix sizes 1..m.
ProgressiveError progressive_error(const std::vector<PointSet>& realisations,
                                   const IntegrationOptions& options);

}  // namespace fsot
