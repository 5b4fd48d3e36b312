#pragma once
#include <memory>
#include <string>
#include <vector>

#include "core/optimizer/target_sampler.h"
#include "density_image.h"
#include "philox.h"
#include "target.h"

namespace fsot {

// Density images already loaded, keyed by file, modification time and channel settings, so that
// live scene edits (a weight, a curve, another class's target) do not re-read and re-integrate
// every image. Holds the few most recently used.
class DensityImageCache {
  public:
    // The density of `spec` (an image target) read from `file`; throws an Error naming the file.
    std::shared_ptr<const DensityImage> get(const std::string& file, const TargetSpec& spec);

  private:
    static constexpr std::size_t kCapacity = 8;
    struct Entry {
        std::string key;
        std::shared_ptr<const DensityImage> image;
    };
    std::vector<Entry> entries_;  // least recently used first
};

// A TargetSampler view of `image` whose CDF and guide table are at `cdf` and `guide`: the
// image's own vectors on the CPU, their device copies on the GPU.
SamplerImage sampler_image(const DensityImage& image, const double* cdf,
                           const std::uint32_t* guide);

// A scene target made ready for the optimizer: nested mixtures flattened into weighted
// components, each uniform or an image density (uniform over coordinates beyond the first two).
// When every component is uniform and the dimension at most kExactUniformMaxDim the target is
// analytic: its projections are known in closed form (uniform_projection.h) and it is never
// sampled.
// The closed-form projection of the uniform cube costs 2^d per bin, a sampled one about the same
// in every dimension: uniform targets are projected exactly up to this dimension and sampled
// above it (measured per dimension: docs/algorithm.md, "Uniform targets in high dimension").
inline constexpr int kExactUniformMaxDim = 2;
// kExactUniformMaxDim, or the environment's FSOT_EXACT_UNIFORM_MAX_DIM (for benchmarks that
// compare the two paths: tools/bench-uniform-dims).
int exact_uniform_max_dim();

class TargetDistribution {
  public:
    // Loads images relative to base_dir (through `cache` when given); errors name `where` and
    // the file.
    static TargetDistribution build(const TargetSpec& spec, int dim, const std::string& base_dir,
                                    const std::string& where, DensityImageCache* cache = nullptr);

    // Analytic: every component uniform and the dimension at most exact_uniform_max_dim(), so the
    // optimizer uses the closed-form projection; a uniform target above it is sampled.
    bool analytic() const { return analytic_; }
    bool uniform() const { return uniform_; }  // every component uniform, whatever the dimension
    int dim() const { return dim_; }

    // The sampler over this target's arrays (core/optimizer/target_sampler.h, shared with the CUDA
    // backend): sample(rng, x) draws one sample, sample_stratified(rng, q, N, shift, x) sample q
    // of a stratified set of N. Valid while this object lives; cheap to make.
    TargetSampler sampler() const;

    struct Component {
        double weight;                              // normalised
        std::shared_ptr<const DensityImage> image;  // null: uniform
    };
    const std::vector<Component>& components() const { return components_; }
    // Cumulative normalised component weights (the last is exactly 1): TargetSampler's array.
    const std::vector<double>& component_cdf() const { return component_cdf_; }

  private:
    int dim_ = 2;
    bool analytic_ = true;
    bool uniform_ = true;
    std::vector<Component> components_;
    std::vector<double> component_cdf_;
    std::vector<SamplerImage> sampler_images_;  // views of the components' images
};

}  // namespace fsot
