#pragma once
// The quality of every subset a benchmark scene defines, from the analysis module
// (core/analysis): low-frequency power and nearest-neighbour distance for uniform targets,
// sliced W2 for image targets, error-image power for error tiles.
#include <memory>
#include <string>
#include <vector>

#include "core/analysis/projected_target.h"
#include "core/point_set.h"
#include "core/scene.h"

namespace fsot::cli {

struct SubsetMeasure {
    std::string subset;   // "all", "class0_red_z0.5", "prefix_256", ...
    std::size_t points;   // its size
    std::string measure;  // "lfp", "nn_min", "sw2", "sw2_sqrt_m", ...
    double value;
};

class CaseQuality {
  public:
    // `subsets`: "default" or "prefixes" (see BenchCase). `quick` takes fewer target samples and
    // directions for sliced W2. `gpu_spectra`: large sets' spectra on the GPU where one is (CUDA
    // runs only: a CPU run must not start CUDA, whose memory would count as the run's).
    CaseQuality(const Scene& scene, const std::string& subsets, bool quick, bool gpu_spectra);
    ~CaseQuality();

    std::vector<SubsetMeasure> measure(const PointSet& points) const;

    // The measure that stands for the case ("lfp", "sw2_sqrt_m" or "error_power"): the worst of it
    // over the subsets is the case's headline.
    const std::string& headline() const { return headline_; }
    // The largest value of `measure` in `values` (NaN when none).
    static double worst(const std::vector<SubsetMeasure>& values, const std::string& measure);

  private:
    struct Subset {
        std::string label;
        std::vector<std::size_t> index;
        std::unique_ptr<ProjectedTarget> image_target;  // null for uniform targets
    };
    const Scene& scene_;
    bool quick_;
    bool gpu_spectra_;
    bool tile_ = false;  // an error tile: error-image measures too
    std::vector<Subset> subsets_;
    std::string headline_;
};

}  // namespace fsot::cli
