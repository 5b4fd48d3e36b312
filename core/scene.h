#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "class_function.h"
#include "dimension.h"
#include "target.h"

namespace fsot {

inline constexpr int kSceneVersion = 1;

// Limits of a scene's values (docs/scene-format.md). The loader refuses values outside them
// with a message that gives the range; none is clamped.
inline constexpr long long kMaxPoints = 1ll << 31;         // points.count
inline constexpr int kMaxTile = 4096;                      // points.tile
inline constexpr int kMaxSpp = 1 << 16;                    // points.spp
inline constexpr int kMaxClasses = 4096;                   // classes
inline constexpr double kMaxClassWeight = 1e6;             // classes[i].weight, mixture weights
inline constexpr int kMaxIterations = 1 << 30;             // optimizer.iterations
inline constexpr int kMaxProjections = 1 << 20;            // optimizer.projections
inline constexpr long long kMaxTargetSamples = 1ll << 31;  // optimizer.min_target_samples
inline constexpr double kMaxStepSize = 1e6;  // optimizer.step_size (pixel scenes need 1e4 and more)
inline constexpr double kMaxOffsetCorrection = 1e6;  // optimizer.max_offset_correction
inline constexpr long long kMaxSeed = 1ll << 62;     // optimizer.seed
inline constexpr int kMaxThreads = 256;              // optimizer.threads, --threads
inline constexpr double kMaxGamma = 1000;            // image targets' gamma
inline constexpr std::size_t kMaxMixtureComponents = 256;
inline constexpr int kMaxMixtureDepth = 8;  // mixtures inside mixtures

enum class Boundary { Bounded, Toroidal };
// bounded: normalised, momentum, annealed and bounded by the point spacing
// (core/optimizer/point_step.h); sgd: step_size times the mean offset (before the bounded rule:
// selectable for comparison).
enum class StepRule { Bounded, Sgd, Adam };
enum class BackendChoice { Auto, Cpu, Cuda };
// Scale of a projection's offsets (see docs/algorithm.md): `kept_fraction` multiplies by m/n as
// the authors' code does (small subclasses pull less per point); `unit` applies eq. 15's 2/n
// derivative alone, the same pull whatever the subclass size.
enum class OffsetScale { KeptFraction, Unit };

struct Domain {
    int dim = 2;
    Boundary boundary = Boundary::Bounded;
};

struct PointLayout {
    std::size_t count = 1024;
    ClassCoordinate coordinate = ClassCoordinate::Index;
    int tile = 0;  // Pixel: tile size T (count = T * T * spp)
    int spp = 1;   // Pixel: samples per pixel
};

struct ClassSpec {
    std::string name;
    double weight = 1.0;  // kappa >= 0; 0 costs nothing
    ClassFunction function;
    TargetSpec target;
};

struct OptimizerSettings {
    int iterations = 1024;
    int projections = 64;    // K per iteration
    double step_size = 1.0;  // eta
    StepRule rule = StepRule::Bounded;
    double momentum = 0.9;  // bounded: heavy-ball momentum beta
    double anneal = 0.4;    // bounded: last fraction of the iterations, step shrinking to 1/20
    // first fraction of the iterations over which the thresholds open from the top 1/16 of
    // their range to all of it (core/optimizer/threshold_growth.h); 0: off
    double growth = 0;
    double adam_beta1 = 0.9, adam_beta2 = 0.99, adam_epsilon = 1e-8;
    double target_oversampling = 3;  // c: sampled targets draw c * m samples
    // sampled targets: a class's projections of its largest kept set m use at least this many
    // samples, max(c m, min_target_samples) (its c raised to that); 0 = c m only
    long long min_target_samples = 0;
    bool stratified_targets = true;     // stratify target samples by mass (else independent draws)
    bool offset_correction = true;      // gamma of eq. 16
    double max_offset_correction = 16;  // bound on gamma (tiny bins)
    OffsetScale offset_scale = OffsetScale::KeptFraction;
    double axis_probability = 0.0;  // chance that a direction is a coordinate axis
    // after the last iteration, exchange the positions of neighbours of different classes where
    // that makes the classes bluer (core/label_swaps.h)
    bool label_swaps = false;
    std::uint64_t seed = 133742;
    int threads = 0;  // 0 = all hardware threads
    BackendChoice backend = BackendChoice::Auto;
};

struct Scene {
    std::string name;
    Domain domain;
    PointLayout points;
    std::vector<ClassSpec> classes;
    OptimizerSettings optimizer;
    std::string base_dir;  // folder that relative image paths are resolved against

    // Throws an Error naming the offending key path (e.g. "classes[1].function.points[2].w").
    void validate() const;
    // Class coordinate of point i: (i + 0.5) / n, or the pixel index for pixel coordinates.
    double index_coordinate(std::size_t i) const {
        return (static_cast<double>(i) + 0.5) / static_cast<double>(points.count);
    }
};

const char* to_string(Boundary b);
const char* to_string(StepRule r);
const char* to_string(BackendChoice b);
const char* to_string(OffsetScale s);
BackendChoice backend_from_string(const std::string& s);  // throws

}  // namespace fsot
