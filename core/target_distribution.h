#pragma once
#include <memory>
#include <string>
#include <vector>

#include "density_image.h"
#include "philox.h"
#include "target.h"

namespace fsot {

// A scene target made ready for the optimizer: nested mixtures flattened into weighted
// components, each uniform or an image density (uniform over coordinates beyond the first two).
// When every component is uniform the target is analytic: its projections are known in closed
// form (uniform_projection.h) and it is never sampled.
class TargetDistribution {
public:
    // Loads images relative to base_dir; errors name `where` and the file.
    static TargetDistribution build(const TargetSpec& spec, int dim, const std::string& base_dir,
                                    const std::string& where);

    bool analytic() const { return analytic_; }
    int dim() const { return dim_; }
    // One sample in [0,1]^dim.
    void sample(Philox& rng, double* x) const;
    // Sample q of a stratified set of N: the uniform number that picks the component and the
    // pixel is (q + xi) / N, so every pixel receives its share of the N samples up to one, and
    // the positions within pixels (and the uniform coordinates) follow the R_d Kronecker
    // sequence frac(shift + q alpha) (Roberts 2018), so that the consecutive samples that share
    // a pixel are spread over it too. `shift` (dim numbers in [0,1), one per set) is the random
    // rotation that keeps the set unbiased.
    void sample_stratified(Philox& rng, std::size_t q, std::size_t N, const double* shift, double* x) const;

    struct Component {
        double weight;                               // normalised
        std::shared_ptr<const DensityImage> image;   // null: uniform
    };
    const std::vector<Component>& components() const { return components_; }

private:
    int dim_ = 2;
    bool analytic_ = true;
    std::vector<Component> components_;
    std::vector<double> component_cdf_;
    double kronecker_[8] = {};
};

}  // namespace fsot
