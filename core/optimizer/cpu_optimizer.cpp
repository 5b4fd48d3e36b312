// The FSOT optimizer on the CPU: K projections per iteration spread over a thread pool, each
// thread accumulating offsets into its own buffer, summed in thread order (bit-identical results
// for the same scene, seed and thread count).
#include <algorithm>
#include <cmath>
#include <memory>

#include "core/class_members.h"
#include "core/dimension.h"
#include "core/error.h"
#include "core/optimizer.h"
#include "core/optimizer/kept_points.h"
#include "core/optimizer/optimizer_setup.h"
#include "core/optimizer/point_step.h"
#include "core/optimizer/projection.h"
#include "core/optimizer/projection_sort.h"
#include "core/optimizer/sampled_bin.h"
#include "core/optimizer/scratch_block.h"
#include "core/optimizer/target_pool.h"
#include "core/target_distribution.h"
#include "core/thread_pool.h"

namespace fsot {
namespace {

int resolve_threads(int requested) {
    if (requested > 0) return requested;
    unsigned hw = std::thread::hardware_concurrency();
    return hw ? static_cast<int>(hw) : 1;
}

// Per-thread working memory, reused across projections.
struct Scratch {
    std::vector<ProjectedPoint> projected;  // kept points, sorted by projection
    ScratchBlock block;                     // a sort's scratch, then the projection's bins
    std::vector<std::uint32_t> counts;
    std::vector<std::uint32_t> kept;  // pixel-class kept sets
    std::vector<double> sorted;       // a sampled target's projected samples
    // n records of `stride` doubles: the offsets' sum (d), then for the bounded rule the sums of
    // their weights w and of w * spacing (one record per point: one cache line per kept point)
    std::vector<double> offsets;
};

class CpuOptimizer final : public Optimizer {
  public:
    explicit CpuOptimizer(const Scene& scene) { set_scene(scene); }

    void set_scene(const Scene& scene) override {
        OptimizerSetup setup =
            build_optimizer_setup(scene, &images_);  // throws before anything changes
        const int threads = resolve_threads(scene.optimizer.threads);
        std::unique_ptr<ThreadPool> pool = pool_ && pool_->size() == threads
                                               ? std::move(pool_)
                                               : std::make_unique<ThreadPool>(threads);
        const bool keep = points_.size() == scene.points.count && points_.dim == scene.domain.dim;
        scene_ = scene;
        setup_ = std::move(setup);
        pool_ = std::move(pool);
        pools_.assign(setup_.classes.size(), {});
        for (std::size_t t = 0; t < setup_.classes.size(); ++t)
            pools_[t].resize(setup_.classes[t].pool_size * scene.domain.dim);
        choices_.resize(scene.optimizer.projections);
        scratch_.resize(threads);
        if (!keep) reset(scene.optimizer.seed);
        // A live switch of the step rule starts the new rule's state at zero (as a fresh run does).
        else if (!step_state_ready())
            reset_moments();
    }

    void set_points(const PointSet& p) override {
        if (p.size() != scene_.points.count || p.dim != scene_.domain.dim)
            throw Error("initial points: " + std::to_string(p.size()) + " points of dimension " +
                        std::to_string(p.dim) + ", the scene has " +
                        std::to_string(scene_.points.count) + " of dimension " +
                        std::to_string(scene_.domain.dim));
        points_ = p;
        reset_moments();
    }

    // The step rule's per-point state, zero: Adam's moments when the scene steps by Adam, the
    // bounded rule's velocity and back-off count when it steps by that; none otherwise (at a
    // million 2D points Adam's are 32 MB that the other rules never read).
    void reset_moments() {
        const bool adam = scene_.optimizer.rule == StepRule::Adam;
        const bool bounded = scene_.optimizer.rule == StepRule::Bounded;
        auto set = [](std::vector<double>& v, bool used, std::size_t size) {
            if (used)
                v.assign(size, 0.0);
            else
                std::vector<double>().swap(v);
        };
        set(adam_m_, adam, points_.coords.size());
        set(adam_v_, adam, points_.coords.size());
        set(velocity_, bounded, points_.coords.size());
        set(back_offs_, bounded, points_.size());
    }

    // Whether the per-point state of the scene's step rule exists (reset_moments()).
    bool step_state_ready() const {
        switch (scene_.optimizer.rule) {
        case StepRule::Adam: return adam_m_.size() == points_.coords.size();
        case StepRule::Bounded: return velocity_.size() == points_.coords.size();
        default: return true;
        }
    }

    void reset(std::uint64_t seed) override {
        set_points(white_noise(scene_.points.count, scene_.domain.dim, seed));
        iteration_ = 0;
        last_displacement_ = 0;
    }

    void step(int iterations) override {
        for (int it = 0; it < iterations; ++it) {
            accumulate_offsets();
            apply_step();
            ++iteration_;
        }
    }

    void finish() override {}  // step() returns when its work is done

    PointSet points() const override { return points_; }
    std::uint64_t iteration() const override { return iteration_; }
    double last_displacement() const override { return last_displacement_; }
    std::string description() const override {
        return "cpu (" + std::to_string(pool_->size()) + " thread" +
               (pool_->size() > 1 ? "s)" : ")");
    }

  private:
    // Every projection's class, threshold, instance, direction and shift, from its own Philox
    // stream (so they do not depend on the thread count), before any work: the pools below are
    // drawn only for the classes some projection picked.
    void choose_projections() {
        const OptimizerSettings& o = scene_.optimizer;
        const int d = scene_.domain.dim;
        const bool torus = scene_.domain.boundary == Boundary::Toroidal;
        const double share = threshold_share(iteration_, o.iterations, o.growth);
        for (int k = 0; k < o.projections; ++k) {
            Philox rng(o.seed, stream_id(Stream::Projection, iteration_),
                       static_cast<std::uint64_t>(k));
            choices_[k] = choose_projection(
                rng, setup_.class_cdf.data(), static_cast<int>(setup_.class_cdf.size()),
                setup_.instances.data(), d, torus, o.axis_probability, k, o.projections, share);
        }
    }

    // Sampled targets draw one pool per picked class and iteration, c times the class's largest
    // kept set, shared by the iteration's projections: drawing (Philox, CDF inversion) costs more
    // than projecting and sorting, so this divides the sampling work by about K. Each sample has
    // its own counter, so the pool does not depend on the thread count.
    void draw_target_pools() {
        const OptimizerSettings& o = scene_.optimizer;
        const int d = scene_.domain.dim, T = pool_->size();
        std::vector<char> picked(setup_.classes.size(), 0);
        for (const ProjectionChoice& c : choices_) picked[c.class_index] = 1;
        for (std::size_t t = 0; t < setup_.classes.size(); ++t) {
            if (!picked[t] || setup_.classes[t].target.analytic()) continue;
            const std::size_t N = setup_.classes[t].pool_size;
            const TargetSampler sampler = setup_.classes[t].target.sampler();
            double shift[kMaxDimension];
            pool_shift(o.seed, iteration_, static_cast<int>(t), d, shift);
            pool_->run([&](int thread) {
                draw_target_pool(sampler, o.stratified_targets, o.seed, iteration_,
                                 static_cast<int>(t), N, shift, thread * N / T,
                                 (thread + 1) * N / T, pools_[t].data());
            });
        }
    }

    void accumulate_offsets() {
        choose_projections();
        draw_target_pools();
        const int K = scene_.optimizer.projections, T = pool_->size();
        pool_->run([&](int thread) {
            Scratch& s = scratch_[thread];
            s.offsets.assign(points_.size() * stride(), 0.0);
            for (int k = thread * K / T; k < (thread + 1) * K / T; ++k) run_projection(k, s);
        });
        // Sum the per-thread buffers in thread order, in parallel over points.
        const std::size_t total = scratch_[0].offsets.size();
        pool_->run([&](int thread) {
            std::size_t lo = thread * total / T, hi = (thread + 1) * total / T;
            double* acc = scratch_[0].offsets.data();
            for (int t = 1; t < T; ++t) {
                const double* o = scratch_[t].offsets.data();
                for (std::size_t i = lo; i < hi; ++i) acc[i] += o[i];
            }
        });
    }

    bool bounded() const { return scene_.optimizer.rule == StepRule::Bounded; }
    std::size_t stride() const { return scene_.domain.dim + (bounded() ? 2 : 0); }

    void run_projection(int k, Scratch& s) {
        const OptimizerSettings& o = scene_.optimizer;
        const int d = scene_.domain.dim;
        const bool torus = scene_.domain.boundary == Boundary::Toroidal;
        const ProjectionChoice& c = choices_[k];
        KeptSet kept =
            kept_set(setup_.classes[c.class_index].members, scene_.points, c.z, c.instance, s.kept);
        const std::size_t m = kept.size;
        if (m == 0) return;

        // The block holds the sorts' scratch, then the bins: room for all of them at once.
        const std::size_t samples = pool_samples(c.class_index, m);
        s.block.reserve(std::max(
            {sizeof(ProjectedPoint) * m, sizeof(double) * samples, sizeof(TargetBin) * m}));
        s.projected.resize(m);
        for (std::size_t r = 0; r < m; ++r) {
            std::uint32_t i = kept.index[r];
            s.projected[r] = {project(points_.point(i), c.theta, c.shift, d, torus), i};
        }
        sort_projected(s.projected.data(), m, s.block.as<ProjectedPoint>(m), s.counts);

        const TargetBin* bins = target_bins(c, m, s);
        const double scale =
            projection_offset_scale(o.offset_scale == OffsetScale::Unit, m, points_.size(),
                                    setup_.classes[c.class_index].members.offset_factor);
        const std::size_t stride = this->stride();
        const bool weights = bounded();  // the bounded rule's weights (core/optimizer/point_step.h)
        const double spacing = kept_spacing(double(m), d);
        for (std::size_t r = 0; r < m; ++r) {
            const std::uint32_t i = s.projected[r].index;
            const double delta = rank_offset(bins[r], s.projected[r].p, scale);
            double* acc = s.offsets.data() + std::size_t(i) * stride;
            for (int j = 0; j < d; ++j) acc[j] += delta * c.theta[j];
            if (weights) {
                const double w = rank_weight(bins[r], scale);
                acc[d] += w;
                acc[d + 1] += w * spacing;
            }
        }
    }

    // How many samples of its pool a sampled target's projection of m points takes (0 for
    // analytic targets).
    std::size_t pool_samples(int class_index, std::size_t m) const {
        if (setup_.classes[class_index].target.analytic()) return 0;
        const std::size_t P = pools_[class_index].size() / scene_.domain.dim;
        return target_sample_count(scene_.optimizer.target_oversampling, m, P);
    }

    // The m bins of the class's projected target: closed form for uniform targets, else from
    // c * m samples of the class's pool. They live in the thread's scratch block (the sorts are
    // done with it) until the next projection.
    const TargetBin* target_bins(const ProjectionChoice& c, std::size_t m, Scratch& s) {
        const OptimizerSettings& o = scene_.optimizer;
        const int d = scene_.domain.dim;
        const bool torus = scene_.domain.boundary == Boundary::Toroidal;
        const double max_gamma = o.offset_correction ? o.max_offset_correction : 1.0;
        const TargetDistribution& target = setup_.classes[c.class_index].target;
        TargetBin* bins = nullptr;
        if (target.analytic()) {
            bins = s.block.as<TargetBin>(m);
            uniform_bins(ProjectedUniformCube(c.theta, d), static_cast<int>(m), max_gamma, bins);
        } else {
            // c * m samples from this iteration's pool of the class: every (pool / N)-th one, which
            // keeps a stratified pool stratified.
            const std::vector<double>& pool = pools_[c.class_index];
            const std::size_t P = pool.size() / d;
            const std::size_t N = target_sample_count(o.target_oversampling, m, P);
            s.sorted.resize(N);
            for (std::size_t q = 0; q < N; ++q) {
                const double* x = pool.data() + (q * P / N) * d;
                s.sorted[q] = project(x, c.theta, c.shift, d, torus);
            }
            sort_values(s.sorted.data(), N, s.block.as<double>(N), s.counts);
            bins = s.block.as<TargetBin>(m);
            for (std::size_t j = 0; j < m; ++j)
                bins[j] = sampled_bin(s.sorted.data(), N, m, j, max_gamma);
        }
        if (!o.offset_correction)
            for (std::size_t j = 0; j < m; ++j) bins[j].gamma = 1.0;
        return bins;
    }

    // Every point moves by its mean offset (core/optimizer/point_step.h), in parallel over points;
    // the squared displacements are summed per thread, then in thread order.
    void apply_step() {
        PointStepRule rule = point_step_rule(scene_);
        adam_bias(rule, iteration_);
        const double inv_k = 1.0 / scene_.optimizer.projections;
        const int d = scene_.domain.dim, T = pool_->size();
        const std::size_t n = points_.size();
        double* D = scratch_[0].offsets.data();
        const std::size_t stride = this->stride();
        const bool weights = bounded();
        const bool adam = scene_.optimizer.rule == StepRule::Adam;
        rule.anneal =
            anneal_factor(iteration_, scene_.optimizer.iterations, scene_.optimizer.anneal);
        rule.iteration = iteration_;
        std::vector<double> moved2(T, 0.0);
        pool_->run([&](int thread) {
            double sum = 0;
            for (std::size_t i = thread * n / T; i < (thread + 1) * n / T; ++i) {
                double* mean = D + i * stride;
                for (int j = 0; j < d; ++j) mean[j] *= inv_k;
                PointState state;
                if (adam) {
                    state.adam_m = adam_m_.data() + i * d;
                    state.adam_v = adam_v_.data() + i * d;
                }
                if (weights) {
                    state.velocity = velocity_.data() + i * d;
                    state.back_offs = back_offs_.data() + i;
                    state.weight = mean[d] * inv_k;
                    state.spacing = mean[d + 1] * inv_k;
                    state.index = i;
                }
                sum += step_point(rule, d, mean, points_.coords.data() + i * d, state);
            }
            moved2[thread] = sum;
        });
        double total = 0;
        for (double m : moved2) total += m;
        last_displacement_ = std::sqrt(total / double(n));
    }

    Scene scene_;
    PointSet points_;
    OptimizerSetup setup_;
    DensityImageCache images_;                // live edits keep their loaded images
    std::vector<ProjectionChoice> choices_;   // this iteration's, one per projection
    std::vector<std::vector<double>> pools_;  // per class: this iteration's target samples (n x d)
    std::unique_ptr<ThreadPool> pool_;
    std::vector<Scratch> scratch_;
    std::vector<double> adam_m_, adam_v_;
    std::vector<double> velocity_, back_offs_;  // bounded rule
    std::uint64_t iteration_ = 0;
    double last_displacement_ = 0;
};

}  // namespace

std::unique_ptr<Optimizer> make_cpu_optimizer(const Scene& scene) {
    return std::make_unique<CpuOptimizer>(scene);
}

}  // namespace fsot
