// The FSOT optimizer on the CPU: K projections per iteration spread over a thread pool. From
// kRoundsFrom points it works in rounds: each thread projects, sorts and bins a run of
// consecutive projections and keeps every kept point's offset; then the threads add the round's
// offsets into the one accumulator in projection order (add_round()). Every point's offsets are
// so summed in the order k = 0 .. K-1: the points are bit-identical for the same scene and seed
// on any number of threads, and no thread holds an accumulator of its own (docs/bench.md,
// "Memory"). Smaller scenes keep an accumulator per thread, summed in thread order
// (accumulate_own_sums()): bit-identical for the same scene, seed and thread count. A sampled
// target whose samples are Kronecker points (stratified, one component, no table) keeps no pool
// (pool_point() draws each sample where it is read), and its large projections are worked by all
// threads together, one at a time, in one block (run_shared_projection()): the same points as with
// the pool, bit for bit (but for the order of equal projections where a crowd of them is sorted by
// std::sort).
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include "core/class_members.h"
#include "core/dimension.h"
#include "core/error.h"
#include "core/optimizer.h"
#include "core/optimizer/cpu_test_hooks.h"
#include "core/optimizer/kept_points.h"
#include "core/optimizer/optimizer_setup.h"
#include "core/optimizer/point_step.h"
#include "core/optimizer/projection.h"
#include "core/optimizer/projection_sort.h"
#include "core/optimizer/sampled_bin.h"
#include "core/optimizer/scratch_block.h"
#include "core/optimizer/target_pool.h"
#include "core/optimizer/target_sampler.h"
#include "core/target_distribution.h"
#include "core/thread_pool.h"

namespace fsot {
namespace {

bool g_keep_target_pools = false;  // cpu_testing::keep_target_pools()

int resolve_threads(int requested) {
    if (requested > 0) return requested;
    unsigned hw = std::thread::hardware_concurrency();
    return hw ? static_cast<int>(hw) : 1;
}

// What one kept point of a projection adds to its point: the offset along theta (eq. 14) and,
// for the bounded rule, its weight (core/optimizer/point_step.h). It takes the place of the
// point's bin once the offset is known.
struct KeptOffset {
    double offset;
    double weight;
};
static_assert(sizeof(KeptOffset) == sizeof(TargetBin), "a kept offset replaces its bin");

// Bytes per kept point of a round in a thread's block: the sort's scratch (a 12-byte copy and a
// 4-byte bucket count), then the bin, then the kept offset, one after another in the same place.
constexpr std::size_t kBlockBytesPerKept = sizeof(TargetBin);
static_assert(sizeof(ProjectedPoint) + sizeof(std::uint32_t) <= kBlockBytesPerKept,
              "the sort's scratch fits the bins' place");

// Kept points from which a projection's offsets are added by the threads together, split by rank
// (CpuOptimizer::add_round()), with a hand-over to the pool of its own; smaller ones are
// reordered by owner of the points while in cache, and a run of them added in one hand-over.
constexpr std::size_t kSplitByRank = 1 << 14;

// Points from which the threads add their offsets into one accumulator in rounds; below, each
// thread sums its share of the projections into sums of its own (T x 32 bytes a 2D point under
// the bounded rule: 4 MB each at 2^17 points), added in thread order as before the rounds. The
// rounds move every kept point's offset between cores, which costs small scenes on 2 threads
// 6 to 64% more CPU time (docs/bench.md "Memory"); the points of small scenes so depend on the
// thread count, those of large ones do not.
constexpr std::size_t kRoundsFrom = 1 << 17;

// Kept points a thread's share of a round may hold at least, whatever n (28 bytes each: 1.8 MB):
// rounds of small kept sets cost hand-overs to the pool; three-class (2049 points, 2 threads)
// took less CPU time at 2^16 than at 2^14 and 2^12.
constexpr std::size_t kMinRoundKept = 1 << 16;

// Kept points from which a projection of a class whose target is drawn where it is read (no
// stored pool: pool_samples_are_kronecker()) is worked by all threads together, one projection at a
// time (CpuOptimizer::run_shared_projection()), in one block: its c m samples drawn and sorted,
// their bins, then its kept points. The threads' rounds would hold T projections' kept points
// and target samples at once (at a million points and c = 3, 2 x 76 bytes a point).
constexpr std::size_t kSharedFrom = 1 << 16;

// The shared block's bytes for a projection of m kept points and N target samples, one use
// after another: the N projected samples as drawn at byte 0 and sorted at the block's end; then
// the m bins at byte 0 (the sorted samples still read); then the m kept points sorted at
// 16 m and as projected at 28 m (the samples no longer read; the bins are).
std::size_t shared_block_bytes(std::size_t m, std::size_t N) {
    const std::size_t values = sizeof(double) * N, bins = sizeof(TargetBin) * m;
    const std::size_t bytes =
        std::max({2 * values, bins + values, bins + 2 * sizeof(ProjectedPoint) * m});
    return (bytes + 15) / 16 * 16;
}

// Buckets of shared_sort()'s distribution pass for n values: about 64 values a bucket, at most
// 1024 (a thread's scatter then writes 1024 streams; at 2^18 and 2^20 2D points a sampled
// iteration took 6 to 10% less CPU time than with 4096 or 2048, 512 took 45% more).
std::uint32_t shared_buckets(std::size_t n) {
    return static_cast<std::uint32_t>(std::clamp<std::size_t>(n / 64, 1, 1024));
}

// shared_sort()'s buckets for n values of a projection that lie in [least, largest]:
// shared_buckets(n) equal intervals; values outside (by rounding) go to the first or the last.
struct SharedBuckets {
    double lo = 0, scale = 0;
    std::uint32_t count = 1;
    SharedBuckets(std::size_t n, double least, double largest)
        : lo(least), count(shared_buckets(n)) {
        if (largest > least) scale = double(count) / (largest - least) * (1 - 1e-12);
    }
    std::uint32_t operator()(double v) const {
        const double t = (v - lo) * scale;
        return t <= 0 ? 0 : t < count ? static_cast<std::uint32_t>(t) : count - 1;
    }
};

// The bounds of project() over the unit cube, where every point and every sample of a target
// whose draws read no table lies (uniform components, a one-pixel image; also on the torus).
void unit_cube_projection_bounds(const double* theta, int d, double& lo, double& hi) {
    lo = hi = 0;
    for (int j = 0; j < d; ++j) (theta[j] < 0 ? lo : hi) += theta[j];
}

// A bucket of more values than this (clustered data) is sorted by std::sort, in place; smaller
// ones by the distribution sort with a thread's scratch (kLocalSortMax x 16 bytes: 3 million
// samples in 1024 buckets are about 3000 a bucket).
constexpr std::size_t kLocalSortMax = 1 << 14;

// One projection of a thread's round: its kept points are entries [first, first + size) of the
// thread's arrays.
struct RoundProjection {
    int k;
    std::size_t first, size;
    double spacing;  // kept_spacing(size, d)
    bool by_rank;    // added split by rank (add_round()); else by owner, from entry `groups` on
    std::size_t groups;
};

// A kept point's index and offset, while group_by_owner() reorders a small projection's.
struct OwnedOffset {
    std::uint32_t index;
    KeptOffset offset;
};

// Per-thread working memory, reused across rounds and iterations.
struct Scratch {
    // The round's kept points, projection after projection, each projection's sorted by p.
    std::vector<ProjectedPoint> projected;
    ScratchBlock block;  // kBlockBytesPerKept for each entry of `projected`
    std::vector<RoundProjection> round;
    // Per projection added by owner: T + 1 starts of the owners' runs of its kept points.
    std::vector<std::uint32_t> groups;
    std::vector<std::uint32_t> next;   // group_by_owner()'s next entry of each owner
    std::vector<OwnedOffset> reorder;  // group_by_owner()'s copy (small projections only)
    std::vector<double> own_sums;      // small scenes: the thread's sums (own_sums())
    std::vector<std::uint32_t> kept;   // pixel-class kept sets
    std::vector<double> sorted;        // a sampled target's projected samples
    ScratchBlock sample_block;         // their sort's scratch (sample_sort_bytes())
    // A shared projection's (run_shared_projection()): the thread's share's bucket counts, then
    // its starts in the buckets (shared_sort()), and its buckets' sort scratch.
    std::vector<std::uint32_t> buckets;
    ScratchBlock local;

    // Room for a round of `kept` points and a sampled target's `samples` with `sample_bytes` of
    // sort scratch, made before the round: arrays that grew between uses would leave holes in
    // the heap (scratch_block.h).
    void reserve(std::size_t kept, std::size_t samples, std::size_t sample_bytes) {
        grow(projected, kept);
        block.reserve(kept * kBlockBytesPerKept);
        grow(sorted, samples);
        sample_block.reserve(sample_bytes);
    }

  private:
    template <typename T>
    static void grow(std::vector<T>& v, std::size_t size) {
        if (v.size() >= size) return;
        std::vector<T>().swap(v);  // free the old array first: both at once would double the peak
        v.resize(size);
    }
};

// A sampled class's draws in an iteration: its sampler and its pool's shift.
struct ClassDraw {
    TargetSampler sampler;
    double shift[kMaxDimension] = {};
    bool fixed_pixel = false;  // draw_pool_sample()
};

// Whether the bucket counts of the sort of N target samples fit the place of the m kept points'
// bins, free between the kept points' sort and the bins (with the default oversampling c = 3,
// and any c up to 4).
bool sample_counts_in_block(std::size_t N, std::size_t m) {
    return sizeof(std::uint32_t) * N <= kBlockBytesPerKept * m;
}

// The sample block's bytes for the sort of N samples matched with m kept points: a copy of the
// samples, and their counts unless they fit the block.
std::size_t sample_sort_bytes(std::size_t N, std::size_t m) {
    return N * sizeof(double) + (sample_counts_in_block(N, m) ? 0 : N * sizeof(std::uint32_t));
}

// The bounded rule's back-off count (core/optimizer/point_step.h) as the CPU keeps it, one byte
// a point: counts beyond 255 stay 255, a step multiplier of 0.5^255, which is no step either.
std::uint8_t stored_back_offs(double count) {
    return count < 255 ? static_cast<std::uint8_t>(count) : std::uint8_t{255};
}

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
        // cpu_testing::keep_target_pools(): every sampled target stored in a pool and worked in
        // the threads' rounds, as before shared projections (tests compare the two)
        const bool pool_all = g_keep_target_pools;
        pools_.assign(setup_.classes.size(), {});
        drawn_.assign(setup_.classes.size(), 0);
        draws_.assign(setup_.classes.size(), {});
        for (std::size_t t = 0; t < setup_.classes.size(); ++t) {
            const TargetDistribution& target = setup_.classes[t].target;
            drawn_[t] =
                !target.analytic() && !pool_all &&
                pool_samples_are_kronecker(target.sampler(), scene.optimizer.stratified_targets);
            if (!drawn_[t]) pools_[t].resize(setup_.classes[t].pool_size * scene.domain.dim);
        }
        choices_.resize(scene.optimizer.projections);
        kept_sizes_.resize(scene.optimizer.projections);
        shared_.resize(scene.optimizer.projections);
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
        if (bounded)
            back_offs_.assign(points_.size(), 0);
        else
            std::vector<std::uint8_t>().swap(back_offs_);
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
    // its own counter, so the pool does not depend on the thread count. A target whose draws
    // read no table, stratified (drawn_), is not stored: pool_point() computes sample i where it
    // is read.
    void draw_target_pools() {
        const OptimizerSettings& o = scene_.optimizer;
        const int d = scene_.domain.dim, T = pool_->size();
        std::vector<char> picked(setup_.classes.size(), 0);
        for (const ProjectionChoice& c : choices_) picked[c.class_index] = 1;
        for (std::size_t t = 0; t < setup_.classes.size(); ++t) {
            if (!picked[t] || setup_.classes[t].target.analytic()) continue;
            const std::size_t N = setup_.classes[t].pool_size;
            ClassDraw& draw = draws_[t];
            draw.sampler = setup_.classes[t].target.sampler();
            draw.fixed_pixel = draw.sampler.components == 1 && draws_read_no_table(draw.sampler);
            double* shift = draw.shift;
            pool_shift(o.seed, iteration_, static_cast<int>(t), d, shift);
            if (drawn_[t]) continue;
            const TargetSampler& sampler = draw.sampler;
            pool_->run([&](int thread) {
                draw_target_pool(sampler, o.stratified_targets, o.seed, iteration_,
                                 static_cast<int>(t), N, shift, thread * N / T,
                                 (thread + 1) * N / T, pools_[t].data());
            });
        }
    }

    // Sample i of class t's pool of this iteration: in the pool, or drawn into `x` (drawn_).
    const double* pool_point(int t, std::size_t i, double* x) const {
        const int d = scene_.domain.dim;
        if (!drawn_[t]) return pools_[t].data() + i * d;
        const ClassDraw& draw = draws_[t];
        draw_pool_sample(draw.sampler, scene_.optimizer.stratified_targets, draw.fixed_pixel,
                         scene_.optimizer.seed, iteration_, t, setup_.classes[t].pool_size,
                         draw.shift, i, x);
        return x;
    }

    // The K projections' offsets, summed per point into offsets_ (stride() doubles a point),
    // round by round (top of the file); a shared projection on its own, by all threads.
    void accumulate_offsets() {
        choose_projections();
        draw_target_pools();
        offsets_.assign(points_.size() * stride(), 0.0);
        if (own_sums()) {
            accumulate_own_sums();
            return;
        }
        for (Scratch& s : scratch_) std::vector<double>().swap(s.own_sums);
        const std::size_t capacity = reserve_rounds(true);
        const int K = scene_.optimizer.projections, T = pool_->size();
        std::vector<int> bounds(T + 1);
        for (int k = 0; k < K; k = bounds[T]) {
            if (shared_[k]) {
                run_shared_projection(k);
                bounds[T] = k + 1;
                continue;
            }
            plan_round(k, capacity, bounds);
            pool_->run([&](int thread) {
                Scratch& s = scratch_[thread];
                s.round.clear();
                s.groups.clear();
                std::size_t first = 0;
                for (int q = bounds[thread]; q < bounds[thread + 1]; ++q) {
                    run_projection(q, first, s);
                    first += kept_sizes_[q];
                }
            });
            add_round();
        }
    }

    // Whether each thread sums its projections' offsets into sums of its own (kRoundsFrom).
    bool own_sums() const { return pool_->size() > 1 && points_.size() < kRoundsFrom; }

    // Small scenes on several threads: each thread sums the offsets of its share of the
    // projections (consecutive ones) into sums of its own, thread 0 into offsets_, and the
    // threads' sums are added in thread order, in parallel over points.
    void accumulate_own_sums() {
        reserve_rounds(false);
        const int K = scene_.optimizer.projections, T = pool_->size();
        const std::size_t total = offsets_.size();
        pool_->run([&](int thread) {
            Scratch& s = scratch_[thread];
            double* sums = offsets_.data();
            if (thread > 0) {
                s.own_sums.assign(total, 0.0);
                sums = s.own_sums.data();
            }
            for (int k = thread * K / T; k < (thread + 1) * K / T; ++k) {
                s.round.clear();
                run_projection(k, 0, s);
                for (const RoundProjection& q : s.round) add_offsets(s, q, 0, q.size, sums);
            }
        });
        pool_->run([&](int thread) {
            const std::size_t lo = thread * total / T, hi = (thread + 1) * total / T;
            double* acc = offsets_.data();
            for (int t = 1; t < T; ++t) {
                const double* o = scratch_[t].own_sums.data();
                for (std::size_t i = lo; i < hi; ++i) acc[i] += o[i];
            }
        });
    }

    // The kept sets' sizes of this iteration's projections, and room in every thread for its
    // kept points, up to the capacity it returns, and the largest sampled target's samples.
    // In `rounds` the capacity is n / T, or one projection's kept set if larger, and with
    // several threads at least kMinRoundKept: small kept sets (pixel classes) share a round
    // instead of paying two hand-overs to the pool each (one thread hands over nothing: its
    // rounds are one projection, added while in cache). Else it is the largest kept set.
    // Shared projections (run_shared_projection(), in rounds only) take none of it: they are
    // worked in the shared block, reserved here for the largest.
    std::size_t reserve_rounds(bool rounds) {
        const int K = scene_.optimizer.projections, T = pool_->size();
        std::size_t capacity = 0, samples = 0, sample_bytes = 0, shared_bytes = 0;
        bool own = false;  // any projection in the threads' rounds
        for (int k = 0; k < K; ++k) {
            const ProjectionChoice& c = choices_[k];
            kept_sizes_[k] = kept_size(c);
            const std::size_t N = pool_samples(c.class_index, kept_sizes_[k]);
            shared_[k] = rounds && drawn_[c.class_index] && kept_sizes_[k] >= kSharedFrom &&
                         !setup_.classes[c.class_index].members.pixel;
            if (shared_[k]) {
                shared_bytes = std::max(shared_bytes, shared_block_bytes(kept_sizes_[k], N));
                continue;
            }
            own = true;
            capacity = std::max(capacity, kept_sizes_[k]);
            samples = std::max(samples, N);
            sample_bytes = std::max(sample_bytes, sample_sort_bytes(N, kept_sizes_[k]));
        }
        if (rounds && own)
            capacity = std::max(capacity,
                                std::max((points_.size() + T - 1) / T, T > 1 ? kMinRoundKept : 0));
        pool_->run([&](int thread) {
            Scratch& s = scratch_[thread];
            s.reserve(capacity, samples, sample_bytes);
            if (shared_bytes) s.local.reserve(kLocalSortMax * kBlockBytesPerKept);
        });
        shared_block_.reserve(shared_bytes);
        return capacity;
    }

    // The round from projection k: thread t takes projections [bounds[t], bounds[t + 1]). The
    // round spans as many projections as the threads can hold (`capacity` kept points each),
    // shared out in consecutive runs of about equal kept points; every thread takes at least
    // one projection while any is left.
    void plan_round(int k, std::size_t capacity, std::vector<int>& bounds) const {
        const int K = scene_.optimizer.projections, T = pool_->size();
        std::size_t total = 0;
        int end = k;
        for (; end < K && !shared_[end] && total + kept_sizes_[end] <= T * capacity; ++end)
            total += kept_sizes_[end];
        const std::size_t share = (total + T - 1) / T;
        bounds[0] = k;
        for (int t = 0; t < T; ++t) {
            int e = bounds[t];
            for (std::size_t held = 0;
                 e < end && (e == bounds[t] || (held < share && held + kept_sizes_[e] <= capacity));
                 ++e)
                held += kept_sizes_[e];
            bounds[t + 1] = e;
        }
    }

    // Adds the round's offsets to offsets_ in projection order (the threads' runs one after
    // another). An index class's projection of many kept points is split by rank among the
    // threads: its ranks' points are distinct, and the reads run in order. Runs of smaller
    // projections (and pixel classes) go to the threads by owner of the points
    // (group_by_owner()), one hand-over to the pool per run, not per projection.
    void add_round() {
        const int T = pool_->size();
        struct Added {
            const Scratch* scratch;
            const RoundProjection* projection;
        };
        std::vector<Added> small;
        auto add_small = [&] {
            if (small.empty()) return;
            pool_->run([&](int thread) {
                for (const Added& a : small) {
                    const std::uint32_t* start =
                        a.scratch->groups.data() + a.projection->groups + thread;
                    add_offsets(*a.scratch, *a.projection, start[0], start[1], offsets_.data());
                }
            });
            small.clear();
        };
        for (const Scratch& s : scratch_)
            for (const RoundProjection& q : s.round) {
                if (!q.by_rank) {
                    small.push_back({&s, &q});
                    continue;
                }
                add_small();
                pool_->run([&](int thread) {
                    add_offsets(s, q, thread * q.size / T, (thread + 1) * q.size / T,
                                offsets_.data());
                });
            }
        add_small();
    }

    // Adds the offsets of entries [begin, end) of projection q of a thread's round
    // (run_projection(); by rank, or by owner after group_by_owner()) to `sums`.
    void add_offsets(const Scratch& s, const RoundProjection& q, std::size_t begin, std::size_t end,
                     double* sums) {
        const int d = scene_.domain.dim;
        const std::size_t stride = this->stride();
        const bool weights = bounded();
        const double* theta = choices_[q.k].theta;
        const ProjectedPoint* projected = s.projected.data() + q.first;
        const KeptOffset* offsets = s.block.at<KeptOffset>(q.first * kBlockBytesPerKept);
        for (std::size_t r = begin; r < end; ++r) {
            double* acc = sums + std::size_t(projected[r].index) * stride;
            const double delta = offsets[r].offset;
            for (int j = 0; j < d; ++j) acc[j] += delta * theta[j];
            if (weights) {
                const double w = offsets[r].weight;
                acc[d] += w;
                acc[d + 1] += w * q.spacing;
            }
        }
    }

    bool bounded() const { return scene_.optimizer.rule == StepRule::Bounded; }
    // Doubles a point in offsets_: the offsets' sum (d), then for the bounded rule the sums of
    // their weights w and of w * spacing (one record per point: one cache line per kept point).
    std::size_t stride() const { return scene_.domain.dim + (bounded() ? 2 : 0); }

    // How many points projection `c` keeps.
    std::size_t kept_size(const ProjectionChoice& c) const {
        return setup_.classes[c.class_index].members.kept_points(c.z, scene_.points.spp);
    }

    // Projection k of the round, its kept points at entry `first` of the thread's arrays: their
    // projections, sorted, their bins, then their offsets in the bins' place.
    void run_projection(int k, std::size_t first, Scratch& s) {
        const OptimizerSettings& o = scene_.optimizer;
        const int d = scene_.domain.dim;
        const bool torus = scene_.domain.boundary == Boundary::Toroidal;
        const ProjectionChoice& c = choices_[k];
        KeptSet kept =
            kept_set(setup_.classes[c.class_index].members, scene_.points, c.z, c.instance, s.kept);
        const std::size_t m = kept.size;
        if (m == 0) return;

        ProjectedPoint* projected = s.projected.data() + first;
        for (std::size_t r = 0; r < m; ++r) {
            const std::uint32_t i = kept.point(r);
            projected[r] = {project(points_.point(i), c.theta, c.shift, d, torus), i};
        }
        const std::size_t at = first * kBlockBytesPerKept;
        sort_projected(projected, m, s.block.place<ProjectedPoint>(at, m),
                       s.block.place<std::uint32_t>(at + sizeof(ProjectedPoint) * m, m));

        TargetBin* bins = target_bins(c, m, s, at);
        const double scale =
            projection_offset_scale(o.offset_scale == OffsetScale::Unit, m, points_.size(),
                                    setup_.classes[c.class_index].members.offset_factor);
        const bool weights = bounded();  // the bounded rule's weights (core/optimizer/point_step.h)
        KeptOffset* offsets = reinterpret_cast<KeptOffset*>(bins);  // in the bins' place
        for (std::size_t r = 0; r < m; ++r) {
            const TargetBin bin = bins[r];
            offsets[r] = {rank_offset(bin, projected[r].p, scale),
                          weights ? rank_weight(bin, scale) : 0.0};
        }
        // (one thread, or a thread with sums of its own, adds every projection by rank, in
        // order: a pixel class's too)
        const bool by_rank = pool_->size() == 1 || own_sums() ||
                             (m >= kSplitByRank && !setup_.classes[c.class_index].members.pixel);
        s.round.push_back({k, first, m, kept_spacing(double(m), d), by_rank, s.groups.size()});
        if (!by_rank) group_by_owner(projected, offsets, m, s);
    }

    // The thread that adds point i's offsets in a run of small projections: blocks of 64 points
    // (2 kB of sums, so that no two threads write one cache line) hashed to threads (a class of
    // an index range, such as three-class's, then still keeps every thread busy). Any fixed
    // choice gives the same sums; this one costs two multiplies, not a division.
    std::size_t owner(std::uint32_t i) const {
        const std::uint32_t block = (i >> 6) * 2654435769u;  // 2^32 / golden ratio
        return static_cast<std::size_t>((std::uint64_t(block) * pool_->size()) >> 32);
    }

    // Reorders a small projection's kept points (their indices and offsets) by owner, each
    // owner's in rank order, and appends the owners' T + 1 starts to s.groups: each thread then
    // reads only its own kept points, in order, while they are still in cache.
    void group_by_owner(ProjectedPoint* projected, KeptOffset* offsets, std::size_t m,
                        Scratch& s) const {
        const int T = pool_->size();
        const std::size_t base = s.groups.size();
        s.groups.resize(base + T + 1, 0);
        std::uint32_t* start = s.groups.data() + base;
        for (std::size_t r = 0; r < m; ++r) ++start[owner(projected[r].index) + 1];
        for (int u = 0; u < T; ++u) start[u + 1] += start[u];
        s.next.assign(start, start + T);
        if (s.reorder.size() < m) s.reorder.resize(m);
        for (std::size_t r = 0; r < m; ++r)
            s.reorder[s.next[owner(projected[r].index)]++] = {projected[r].index, offsets[r]};
        for (std::size_t e = 0; e < m; ++e) {
            projected[e].index = s.reorder[e].index;
            offsets[e] = s.reorder[e].offset;
        }
    }

    // How many samples of its pool a sampled target's projection of m points takes (0 for
    // analytic targets).
    std::size_t pool_samples(int class_index, std::size_t m) const {
        const ActiveClass& a = setup_.classes[class_index];
        if (a.target.analytic()) return 0;
        return target_sample_count(a.oversampling, m, a.pool_size);
    }

    // The m bins of the class's projected target: closed form for uniform targets, else from
    // c * m samples of the class's pool. They go into the thread's block at byte `at`, where the
    // sort of the kept points is done with it.
    TargetBin* target_bins(const ProjectionChoice& c, std::size_t m, Scratch& s, std::size_t at) {
        const OptimizerSettings& o = scene_.optimizer;
        const int d = scene_.domain.dim;
        const bool torus = scene_.domain.boundary == Boundary::Toroidal;
        const double max_gamma = o.offset_correction ? o.max_offset_correction : 1.0;
        const TargetDistribution& target = setup_.classes[c.class_index].target;
        TargetBin* bins = nullptr;
        if (target.analytic()) {
            bins = s.block.place<TargetBin>(at, m);
            uniform_bins(ProjectedUniformCube(c.theta, d), static_cast<int>(m), max_gamma, bins);
        } else {
            // c * m samples from this iteration's pool of the class: every (pool / N)-th one, which
            // keeps a stratified pool stratified.
            const std::size_t P = setup_.classes[c.class_index].pool_size;
            const std::size_t N =
                target_sample_count(setup_.classes[c.class_index].oversampling, m, P);
            if (drawn_[c.class_index]) {
                project_pool_samples(c, P, N, 0, N, s.sorted.data(), nullptr, nullptr);
            } else {
                const double* pool = pools_[c.class_index].data();
                for (std::size_t q = 0; q < N; ++q)
                    s.sorted[q] = project(pool + (q * P / N) * d, c.theta, c.shift, d, torus);
            }
            std::uint32_t* counts =
                sample_counts_in_block(N, m)
                    ? s.block.place<std::uint32_t>(at, N)
                    : s.sample_block.place<std::uint32_t>(sizeof(double) * N, N);
            sort_values(s.sorted.data(), N, s.sample_block.place<double>(0, N), counts);
            bins = s.block.place<TargetBin>(at, m);
            for (std::size_t j = 0; j < m; ++j)
                bins[j] = sampled_bin(s.sorted.data(), N, m, j, max_gamma);
        }
        if (!o.offset_correction)
            for (std::size_t j = 0; j < m; ++j) bins[j].gamma = 1.0;
        return bins;
    }

    // A shared projection (kSharedFrom): all threads project its N target samples (pool_point())
    // and sort them, compute the m bins, then project and sort its kept points and add each
    // one's offset to offsets_, split by rank (the class's points are distinct: no pixel class),
    // all in shared_block_ (shared_block_bytes()). The same bins, kept order and sums as a
    // thread's round gives the projection (run_projection(), add_round()): the samples' sorted
    // values are their values, and the kept points' sort keeps equal projections in kept order as
    // sort_projected() does (but where a crowd of them takes std::sort in either).
    void run_shared_projection(int k) {
        const OptimizerSettings& o = scene_.optimizer;
        const int d = scene_.domain.dim, T = pool_->size();
        const bool torus = scene_.domain.boundary == Boundary::Toroidal;
        const ProjectionChoice& c = choices_[k];
        const ActiveClass& a = setup_.classes[c.class_index];
        const KeptSet kept = kept_set(a.members, scene_.points, c.z, c.instance, scratch_[0].kept);
        const std::size_t m = kept.size;
        if (m == 0) return;
        const std::size_t P = a.pool_size, N = target_sample_count(a.oversampling, m, P);
        const std::size_t bytes = shared_block_bytes(m, N);
        auto share = [T](std::size_t count, int thread) { return thread * count / T; };
        // The samples and the points lie in the unit cube: their buckets are known before they
        // are projected, and each thread counts its share's as it projects them.
        double lo, hi;
        unit_cube_projection_bounds(c.theta, d, lo, hi);
        const SharedBuckets sample_buckets(N, lo, hi), kept_buckets(m, lo, hi);

        // The samples, projected as drawn, then sorted at the block's end.
        double* drawn = shared_block_.place<double>(0, N);
        double* samples = shared_block_.place<double>(bytes - sizeof(double) * N, N);
        pool_->run([&](int thread) {
            std::vector<std::uint32_t>& counts = scratch_[thread].buckets;
            counts.assign(sample_buckets.count, 0);
            project_pool_samples(c, P, N, share(N, thread), share(N, thread + 1), drawn,
                                 &sample_buckets, counts.data());
        });
        shared_sort(
            drawn, samples, N, sample_buckets, [](double v) { return v; },
            [](double* v, std::size_t size, Scratch& s) {
                if (size > kLocalSortMax) return std::sort(v, v + size);
                sort_values(v, size, s.local.place<double>(0, size),
                            s.local.place<std::uint32_t>(sizeof(double) * size, size));
            },
            [](int, std::size_t, std::size_t) {});

        // The bins (each from the sorted samples around it), at byte 0.
        const double max_gamma = o.offset_correction ? o.max_offset_correction : 1.0;
        TargetBin* bins = shared_block_.place<TargetBin>(0, m);
        pool_->run([&](int thread) {
            for (std::size_t j = share(m, thread); j < share(m, thread + 1); ++j) {
                bins[j] = sampled_bin(samples, N, m, j, max_gamma);
                if (!o.offset_correction) bins[j].gamma = 1.0;
            }
        });

        // The kept points, projected after the bins, sorted behind them; each thread adds the
        // offsets of the ranks it sorted.
        ProjectedPoint* sorted = shared_block_.place<ProjectedPoint>(sizeof(TargetBin) * m, m);
        ProjectedPoint* projected = shared_block_.place<ProjectedPoint>(
            sizeof(TargetBin) * m + sizeof(ProjectedPoint) * m, m);
        pool_->run([&](int thread) {
            std::vector<std::uint32_t>& counts = scratch_[thread].buckets;
            counts.assign(kept_buckets.count, 0);
            for (std::size_t r = share(m, thread); r < share(m, thread + 1); ++r) {
                const std::uint32_t i = kept.point(r);
                const double p = project(points_.point(i), c.theta, c.shift, d, torus);
                projected[r] = {p, i};
                ++counts[kept_buckets(p)];
            }
        });
        const double scale = projection_offset_scale(o.offset_scale == OffsetScale::Unit, m,
                                                     points_.size(), a.members.offset_factor);
        const double spacing = kept_spacing(double(m), d);
        const bool weights = bounded();
        const std::size_t stride = this->stride();
        double* sums = offsets_.data();
        shared_sort(
            projected, sorted, m, kept_buckets, [](const ProjectedPoint& q) { return q.p; },
            [](ProjectedPoint* v, std::size_t size, Scratch& s) {
                if (size > kLocalSortMax)
                    return std::sort(
                        v, v + size,
                        [](const ProjectedPoint& x, const ProjectedPoint& y) { return x.p < y.p; });
                sort_projected(v, size, s.local.place<ProjectedPoint>(0, size),
                               s.local.place<std::uint32_t>(sizeof(ProjectedPoint) * size, size));
            },
            [&](int, std::size_t begin, std::size_t end) {
                for (std::size_t r = begin; r < end; ++r) {
                    const TargetBin bin = bins[r];
                    const double delta = rank_offset(bin, sorted[r].p, scale);
                    double* acc = sums + std::size_t(sorted[r].index) * stride;
                    for (int j = 0; j < d; ++j) acc[j] += delta * c.theta[j];
                    if (weights) {
                        const double w = rank_weight(bin, scale);
                        acc[d] += w;
                        acc[d + 1] += w * spacing;
                    }
                }
            });
    }

    // The projections along c of pool samples q P / N of c's class (a pool of P) for q in
    // [q0, q1) into out[q]; with `buckets`, each counted in counts[buckets(p)] too.
    void project_pool_samples(const ProjectionChoice& c, std::size_t P, std::size_t N,
                              std::size_t q0, std::size_t q1, double* out,
                              const SharedBuckets* buckets, std::uint32_t* counts) const {
        const int d = scene_.domain.dim;
        const bool torus = scene_.domain.boundary == Boundary::Toroidal;
        const ClassDraw& draw = draws_[c.class_index];
        if (drawn_[c.class_index] && scene_.optimizer.stratified_targets && draw.fixed_pixel) {
            if (d == 2)
                return project_kronecker<2>(draw, c, d, torus, P, N, q0, q1, out, buckets, counts);
            return project_kronecker<0>(draw, c, d, torus, P, N, q0, q1, out, buckets, counts);
        }
        for (std::size_t q = q0; q < q1; ++q) {
            double x[kMaxDimension];
            const double p =
                project(pool_point(c.class_index, q * P / N, x), c.theta, c.shift, d, torus);
            out[q] = p;
            if (buckets) ++counts[(*buckets)(p)];
        }
    }

    // The projections along c of a stratified target's pool samples q P / N for q in [q0, q1)
    // into out[q] (and counted, as project_pool_samples()), where the samples are Kronecker points
    // (kronecker_pool_sample(): one component, at most one pixel): project() of
    // kronecker_coordinate()'s, bit for bit, with every constant in a local (the stores to `out`
    // would otherwise reload them) and the pool index stepped, not divided. D: the dimension
    // (0: `dim`, at run time).
    template <int D>
    static void project_kronecker(const ClassDraw& draw, const ProjectionChoice& c, int dim,
                                  bool torus, std::size_t P, std::size_t N, std::size_t q0,
                                  std::size_t q1, double* out, const SharedBuckets* buckets,
                                  std::uint32_t* counts) {
        const int d = D ? D : dim;
        double alpha[kMaxDimension], start[kMaxDimension], theta[kMaxDimension],
            shift[kMaxDimension];
        for (int j = 0; j < d; ++j) {
            alpha[j] = draw.sampler.kronecker[j];
            start[j] = draw.shift[j];
            theta[j] = c.theta[j];
            shift[j] = c.shift[j];
        }
        const bool flip = draw.sampler.images[0].cdf != nullptr;  // a one-pixel image's y
        // (v < 2^27: the int32 conversions are floor)
        auto project_sample = [&](std::size_t i) {
            const double index = double(static_cast<std::int32_t>(i & ((1u << 26) - 1)));
            double p = 0;
            for (int j = 0; j < d; ++j) {
                const double v = start[j] + index * alpha[j];
                double x = v - double(static_cast<std::int32_t>(v));
                if (j == 1 && flip) x = 1.0 - x;
                if (torus) {
                    x -= shift[j];
                    if (x < 0) x += 1;
                }
                p += theta[j] * x;
            }
            return p;
        };
        auto store = [&](std::size_t q, double p) {
            out[q] = p;
            if (buckets) ++counts[(*buckets)(p)];
        };
        if (P == N) {  // sample q is pool sample q
            for (std::size_t q = q0; q < q1; ++q) store(q, project_sample(q));
        } else {
            std::size_t i = q0 * P / N, rest = q0 * P % N;
            const std::size_t step = P / N, carry = P % N;
            for (std::size_t q = q0; q < q1; ++q) {
                store(q, project_sample(i));
                i += step;
                rest += carry;
                if (rest >= N) {
                    rest -= N;
                    ++i;
                }
            }
        }
    }

    // Sorts the n values at `in` by key into `out`, by all threads: a distribution pass over
    // `bucket`'s intervals of keys, stable (each bucket's values in the order of `in`, whatever
    // the thread count), from the counts of each thread's share of `in` (thread * n / T on) in
    // its Scratch::buckets; then each thread sorts whole buckets with local(values, size,
    // scratch) and calls then(thread, begin, end) with the ranks [begin, end) it sorted (the
    // buckets from the first that starts at its share of n). Values of one key stay in the
    // order of `in` (local() keeping it, as sort_projected does).
    template <typename V, typename Key, typename Local, typename Then>
    void shared_sort(const V* in, V* out, std::size_t n, const SharedBuckets& bucket, Key key,
                     Local local, Then then) {
        const int T = pool_->size();
        auto share = [T, n](int thread) { return thread * n / T; };
        const std::uint32_t B = bucket.count;
        // Each bucket's start, and each thread's first place in each bucket (bucket-major,
        // thread-minor: the order of `in`).
        starts_.resize(B + 1);
        std::uint32_t sum = 0;
        for (std::uint32_t b = 0; b < B; ++b) {
            starts_[b] = sum;
            for (Scratch& s : scratch_) {
                const std::uint32_t size = s.buckets[b];
                s.buckets[b] = sum;
                sum += size;
            }
        }
        starts_[B] = sum;
        pool_->run([&](int thread) {
            std::uint32_t* next = scratch_[thread].buckets.data();
            for (std::size_t i = share(thread); i < share(thread + 1); ++i)
                out[next[bucket(key(in[i]))]++] = in[i];
        });
        pool_->run([&](int thread) {
            auto first = [&](int t) {
                if (t == T) return B;
                return static_cast<std::uint32_t>(
                    std::lower_bound(starts_.begin(), starts_.begin() + B,
                                     static_cast<std::uint32_t>(share(t))) -
                    starts_.begin());
            };
            const std::uint32_t b0 = first(thread), b1 = first(thread + 1);
            for (std::uint32_t b = b0; b < b1; ++b) {
                const std::size_t size = starts_[b + 1] - starts_[b];
                if (size > 1) local(out + starts_[b], size, scratch_[thread]);
            }
            then(thread, starts_[b0], starts_[b1]);
        });
    }

    // Every point moves by its mean offset (core/optimizer/point_step.h), in parallel over points;
    // the squared displacements are summed per thread, then in thread order.
    void apply_step() {
        PointStepRule rule = point_step_rule(scene_);
        adam_bias(rule, iteration_);
        const double inv_k = 1.0 / scene_.optimizer.projections;
        const int d = scene_.domain.dim, T = pool_->size();
        const std::size_t n = points_.size();
        double* D = offsets_.data();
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
                double back_offs = weights ? back_offs_[i] : 0;
                if (weights) {
                    state.velocity = velocity_.data() + i * d;
                    state.back_offs = &back_offs;
                    state.weight = mean[d] * inv_k;
                    state.spacing = mean[d + 1] * inv_k;
                    state.index = i;
                }
                sum += step_point(rule, d, mean, points_.coords.data() + i * d, state);
                if (weights) back_offs_[i] = stored_back_offs(back_offs);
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
    std::vector<std::size_t> kept_sizes_;     // their kept sets' sizes
    std::vector<std::vector<double>> pools_;  // per class: this iteration's target samples (n x d)
    // Per class: whether its pool is drawn where read (pool_point()), not stored; its draws.
    std::vector<char> drawn_;
    std::vector<ClassDraw> draws_;
    std::vector<char> shared_;           // per projection: run_shared_projection()'s
    ScratchBlock shared_block_;          // their block (shared_block_bytes())
    std::vector<std::uint32_t> starts_;  // shared_sort()'s bucket starts
    std::unique_ptr<ThreadPool> pool_;
    std::vector<Scratch> scratch_;
    std::vector<double> offsets_;  // the iteration's summed offsets, stride() doubles a point
    std::vector<double> adam_m_, adam_v_;
    std::vector<double> velocity_;         // bounded rule
    std::vector<std::uint8_t> back_offs_;  // bounded rule (stored_back_offs())
    std::uint64_t iteration_ = 0;
    double last_displacement_ = 0;
};

}  // namespace

std::unique_ptr<Optimizer> make_cpu_optimizer(const Scene& scene) {
    return std::make_unique<CpuOptimizer>(scene);
}

void cpu_testing::keep_target_pools(bool keep) { g_keep_target_pools = keep; }

}  // namespace fsot
