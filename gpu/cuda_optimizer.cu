// The CUDA optimizer: scene tables and points on the device, one iteration captured as a CUDA
// graph and replayed; the host sees the points only when it asks for them.
#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/optimizer.h"
#include "core/optimizer/kept_points.h"
#include "core/optimizer/optimizer_setup.h"
#include "core/optimizer/point_step.h"
#include "gpu/cuda_check.cuh"
#include "gpu/cuda_optimizer.h"
#include "gpu/cuda_spectrum.cuh"
#include "gpu/cuda_test_hooks.h"
#include "gpu/device_buffer.cuh"
#include "gpu/optimizer_kernels.cuh"

namespace fsot {
namespace {

using gpu::DeviceBuffer;

// Iterations per graph launch: a graph of several iterations spends less time launching.
constexpr int kIterationsPerGraph = 8;
// Most projections one segmented sort takes: CUB sorts up to 500 segments without reading
// anything back to the host, which a graph needs.
constexpr int kMaxChunk = 256;

// cuda_testing hooks.
int g_shared_memory_limit = 0;
int g_fail_at = 0;      // the set_scene step to fail at (1-based; 0: none)
int g_steps_taken = 0;  // steps the last (or current) set_scene took

// One step of set_scene that can fail on the device (an allocation, an upload, a graph
// capture): counted, and failed on purpose where a test asks.
void device_step() {
    ++g_steps_taken;
    if (g_fail_at > 0 && g_steps_taken == g_fail_at) {
        g_fail_at = 0;
        throw Error("cuda backend: injected failure at set_scene step " +
                    std::to_string(g_steps_taken));
    }
}

template <typename T>
void upload(DeviceBuffer<T>& buffer, const std::vector<T>& host, cudaStream_t stream) {
    device_step();
    buffer.upload(host, stream);
}

template <typename T>
void allocate(DeviceBuffer<T>& buffer, std::size_t count) {
    device_step();
    buffer.resize(count);
}

// Device copies of one class's tables.
struct ClassBuffers {
    DeviceBuffer<double> weight;
    DeviceBuffer<std::uint32_t> index;
    DeviceBuffer<std::int32_t> dx, dy;
    DeviceBuffer<double> component_cdf;
    std::vector<DeviceBuffer<double>> image_cdf;
    std::vector<DeviceBuffer<std::uint32_t>> image_guide;
    DeviceBuffer<SamplerImage> images;
    DeviceBuffer<double> pool;
};

// The points and Adam's moments, n x dim each; kept across edits of the same count and dimension.
struct DevicePoints {
    std::size_t n = 0;
    int dim = 0;
    DeviceBuffer<double> x, adam_m, adam_v;
    DeviceBuffer<double> velocity, back_offs;  // the bounded rule's (core/optimizer/point_step.h)
};

// Everything set_scene builds on the device for one scene besides the points: class tables,
// working memory, kernel parameters and the captured graphs. Built whole into a new object,
// then swapped in, so a failed edit leaves the previous one running.
struct DeviceScene {
    std::vector<ClassBuffers> class_buffers;
    DeviceBuffer<gpu::DeviceClass> classes;
    DeviceBuffer<double> class_cdf;
    DeviceBuffer<std::uint32_t> instances;
    DeviceBuffer<unsigned char> picked;
    DeviceBuffer<double> partial;
    DeviceBuffer<unsigned long long> acc;
    DeviceBuffer<unsigned long long> weights;  // the bounded rule's, n x 2 (fixed point)
    DeviceBuffer<gpu::Plan> plan;
    DeviceBuffer<int> seg_begin, seg_end, tseg_begin, tseg_end;
    DeviceBuffer<std::uint32_t> keys[2], vals[2], tkeys[2], tvals[2];
    DeviceBuffer<unsigned long long> keys64[2];
    DeviceBuffer<double> tproj, tsorted;
    DeviceBuffer<unsigned char> sort_temp;
    std::size_t sort_temp_bytes = 0;
    gpu::Params params;
    gpu::LaunchShape shape;
    gpu::Graph graph_one, graph_many;
};

class CudaOptimizerImpl final : public CudaOptimizer {
  public:
    explicit CudaOptimizerImpl(const Scene& scene) {
        FSOT_CUDA_CHECK(cudaSetDevice(0));
        cudaDeviceProp prop{};
        FSOT_CUDA_CHECK(cudaGetDeviceProperties(&prop, 0));
        device_name_ = prop.name;
        tier_limits_ = gpu::configure_kernels(g_shared_memory_limit);
        iteration_counter_.resize(1);
        iteration_counter_.zero(stream_.get());
        state_.resize(1);
        state_.zero(stream_.get());
        set_scene(scene);
    }

    ~CudaOptimizerImpl() override { cudaStreamSynchronize(stream_.get()); }

    // Transactional: the new scene's tables, buffers and graphs (and its points, when the count
    // or dimension changes) are built beside the current ones; they replace them only once
    // every step succeeded.
    void set_scene(const Scene& scene) override {
        g_steps_taken = 0;
        OptimizerSetup setup = build_optimizer_setup(scene, &images_);  // the CPU optimizer's own
        if (scene.points.count > (std::size_t(1) << 30))
            throw Error("points.count: the CUDA backend takes at most 2^30 points");
        stream_.sync();  // the current scene's queued iterations run to the end first
        const bool keep =
            points_ && points_->n == scene.points.count && points_->dim == scene.domain.dim;
        std::unique_ptr<DevicePoints> fresh;
        if (!keep)
            fresh = make_points(
                white_noise(scene.points.count, scene.domain.dim, scene.optimizer.seed));
        DevicePoints& points = keep ? *points_ : *fresh;
        auto next = std::make_unique<DeviceScene>();
        upload_tables(scene, setup, *next);
        allocate_work(scene, setup, points, *next);
        build_graphs(*next);
        stream_.sync();  // every upload done (the host tables may go) and its errors seen

        scene_ = scene;
        device_ = std::move(next);
        if (!keep) {
            points_ = std::move(fresh);
            restart_count();
        }
    }

    void set_points(const PointSet& p) override {
        if (p.size() != points_->n || p.dim != points_->dim)
            throw Error("initial points: " + std::to_string(p.size()) + " points of dimension " +
                        std::to_string(p.dim) + ", the scene has " + std::to_string(points_->n) +
                        " of dimension " + std::to_string(points_->dim));
        stream_.sync();
        points_->x.upload(p.coords, stream_.get());
        points_->adam_m.zero(stream_.get());
        points_->adam_v.zero(stream_.get());
        points_->velocity.zero(stream_.get());
        points_->back_offs.zero(stream_.get());
        stream_.sync();
    }

    void reset(std::uint64_t seed) override {
        set_points(white_noise(points_->n, points_->dim, seed));
        restart_count();
    }

    // Queues the iterations' graph launches and returns; finish() waits for them.
    void step(int iterations) override {
        if (iterations <= 0) return;
        int left = iterations;
        while (left >= kIterationsPerGraph) {
            device_->graph_many.launch(stream_.get());
            left -= kIterationsPerGraph;
        }
        while (left-- > 0) device_->graph_one.launch(stream_.get());
        iteration_ += static_cast<std::uint64_t>(iterations);
    }

    void finish() override { stream_.sync(); }

    PointSet points() const override {
        PointSet out(points_->n, points_->dim);
        points_->x.download(out.coords.data(), out.coords.size(), stream_.get());
        return out;
    }

    std::uint64_t iteration() const override { return iteration_; }

    double last_displacement() const override {
        gpu::IterationState s{};
        state_.download(&s, 1, stream_.get());
        return s.displacement;
    }

    std::string description() const override { return "cuda (" + device_name_ + ")"; }

    const double* device_points() const override { return points_->x.data(); }
    std::size_t size() const override { return points_->n; }
    int dim() const override { return points_->dim; }

    void copy_xy_to_device(float* dst, std::size_t stride, int first) const override {
        const int d = points_->dim;
        if (first < 0 || first >= d)
            throw Error("copy_xy_to_device: no coordinate " + std::to_string(first));
        gpu::enqueue_copy_xy(points_->x.data(), static_cast<int>(points_->n), d, first, dst, stride,
                             stream_.get());
        stream_.sync();
    }

    PowerSpectrum spectrum(const std::vector<std::size_t>& indices,
                           const SpectrumOptions& options) const override {
        const std::size_t n = points_->n;
        if (indices.empty())
            return gpu::device_power_spectrum(points_->x.data(), points_->dim, nullptr, n, options,
                                              spectrum_workspace_, stream_.get());
        std::vector<int> idx(indices.size());
        for (std::size_t k = 0; k < indices.size(); ++k) {
            if (indices[k] >= n) throw Error("spectrum: point index out of range");
            idx[k] = static_cast<int>(indices[k]);
        }
        DeviceBuffer<int> d_idx;
        d_idx.upload(idx, stream_.get());
        return gpu::device_power_spectrum(points_->x.data(), points_->dim, d_idx.data(), idx.size(),
                                          options, spectrum_workspace_, stream_.get());
    }

  private:
    std::unique_ptr<DevicePoints> make_points(const PointSet& start) {
        auto p = std::make_unique<DevicePoints>();
        p->n = start.size();
        p->dim = start.dim;
        cudaStream_t s = stream_.get();
        upload(p->x, start.coords, s);
        allocate(p->adam_m, start.coords.size());
        allocate(p->adam_v, start.coords.size());
        allocate(p->velocity, start.coords.size());
        allocate(p->back_offs, p->n);
        p->adam_m.zero(s);
        p->adam_v.zero(s);
        p->velocity.zero(s);
        p->back_offs.zero(s);
        stream_.sync();  // `start` leaves scope
        return p;
    }

    // Iteration 0: the host's count and the device's counter and state.
    void restart_count() {
        iteration_ = 0;
        iteration_counter_.zero(stream_.get());
        state_.zero(stream_.get());
        stream_.sync();
    }

    // The setup's classes on the device (class_members.h, target_sampler.h), in its order.
    void upload_tables(const Scene& scene, const OptimizerSetup& setup, DeviceScene& d) {
        cudaStream_t s = stream_.get();
        const int dim = scene.domain.dim;
        d.class_buffers.resize(setup.classes.size());
        std::vector<gpu::DeviceClass> classes(setup.classes.size());
        // Host arrays the uploads read from until the stream is synchronised (the member lists
        // too: a class of every point lists none on the host, class_members.h).
        std::vector<std::vector<SamplerImage>> images(setup.classes.size());
        std::vector<std::vector<double>> listed_weight(setup.classes.size());
        std::vector<std::vector<std::uint32_t>> listed_index(setup.classes.size());
        for (std::size_t t = 0; t < setup.classes.size(); ++t) {
            const ActiveClass& a = setup.classes[t];
            const ClassMembers& m = a.members;
            ClassBuffers& b = d.class_buffers[t];
            gpu::DeviceClass& c = classes[t];
            listed_weight[t] = m.listed_weight();
            upload(b.weight, listed_weight[t], s);
            c.weight = b.weight.data();
            c.entries = static_cast<std::uint32_t>(m.entries());
            c.pixel = m.pixel ? 1 : 0;
            c.offset_factor = m.offset_factor;
            if (m.pixel) {
                upload(b.dx, m.dx, s);
                upload(b.dy, m.dy, s);
                c.dx = b.dx.data();
                c.dy = b.dy.data();
            } else {
                listed_index[t] = m.listed_index();
                upload(b.index, listed_index[t], s);
                c.index = b.index.data();
            }
            c.sampled = a.target.analytic() ? 0 : 1;
            if (!c.sampled) continue;
            const auto& comps = a.target.components();
            images[t].resize(comps.size());
            b.image_cdf.resize(comps.size());
            b.image_guide.resize(comps.size());
            for (std::size_t q = 0; q < comps.size(); ++q) {
                if (!comps[q].image) continue;
                const DensityImage& img = *comps[q].image;
                upload(b.image_cdf[q], img.cdf, s);
                upload(b.image_guide[q], img.guide, s);
                images[t][q] = sampler_image(img, b.image_cdf[q].data(), b.image_guide[q].data());
            }
            upload(b.component_cdf, a.target.component_cdf(), s);
            upload(b.images, images[t], s);
            c.target.dim = dim;
            c.target.components = static_cast<int>(comps.size());
            c.target.component_cdf = b.component_cdf.data();
            c.target.images = b.images.data();
            c.target.set_kronecker();
            if (a.pool_size >= (std::size_t(1) << 32))
                throw Error("cuda backend: target pool too large");
            allocate(b.pool, a.pool_size * dim);
            c.pool = b.pool.data();
            c.pool_size = static_cast<std::uint32_t>(a.pool_size);
            c.oversampling = a.oversampling;
            d.shape.pools.push_back({static_cast<int>(t), c.pool_size});
            d.shape.sampled = true;
        }
        upload(d.classes, classes, s);
        upload(d.class_cdf, setup.class_cdf, s);
        upload(d.instances, setup.instances, s);
        allocate(d.picked, setup.classes.size());
        stream_.sync();  // the host vectors above go out of scope
    }

    // Which kernels the scene's projections can need (from each class's fewest and most kept
    // points), their working memory and parameters.
    void allocate_work(const Scene& scene, const OptimizerSetup& setup, DevicePoints& points,
                       DeviceScene& d) {
        const OptimizerSettings& o = scene.optimizer;
        const int K = o.projections;
        std::size_t max_m = 0, max_n = 0;
        bool large = false, large_sampled = false, large_fixed = true;
        const int tiers = d.shape.sampled ? tier_limits_.sampled : tier_limits_.plain;
        for (const ActiveClass& a : setup.classes) {
            const std::size_t lo = a.fewest_kept, hi = a.most_kept;
            const bool sampled = !a.target.analytic();
            auto sort_size = [&](std::size_t m) {
                return sampled ? target_sample_count(a.oversampling, m, a.pool_size) : m;
            };
            const std::size_t size_lo = std::max<std::size_t>(1, sort_size(lo)),
                              size_hi = sort_size(hi);
            std::size_t below = 0;
            for (int tier = 0; tier < tiers; ++tier) {
                const std::size_t cap = gpu::kTierCapacity[tier];
                if (size_lo <= cap && size_hi > below) d.shape.tier_used[tier] = true;
                below = cap;
            }
            if (size_hi > below) {
                large = true;
                if (lo != hi) large_fixed = false;
                max_m = std::max(max_m, hi);
                if (sampled) {
                    large_sampled = true;
                    max_n = std::max(max_n, size_hi);
                }
            }
        }
        d.shape.large = large;
        d.shape.large_sampled = large_sampled;

        cudaStream_t s = stream_.get();
        const std::size_t n = points.n;
        allocate(d.acc, n * points.dim);
        // The bounded rule's weight sums (core/optimizer/point_step.h); its velocity and back-off
        // counts live with the points, kept through live edits as Adam's moments are.
        if (o.rule == StepRule::Bounded) allocate(d.weights, 2 * n);
        allocate(d.plan, K);
        gpu::Params& p = d.params;
        p.tiers = tiers;
        p.step_blocks =
            static_cast<int>(std::min<std::size_t>((n + 255) / 256, 1024));  // a thread per point
        allocate(d.partial, p.step_blocks);

        if (large) {
            p.chunk = std::min(K, kMaxChunk);
            // keep the chunk buffers within ~8 GiB
            const std::size_t per_projection = max_m * 16 + max_n * 32;
            while (p.chunk > 1 && std::size_t(p.chunk) * per_projection > (std::size_t(8) << 30))
                p.chunk /= 2;
            if (std::size_t(p.chunk) * std::max(max_m, max_n) >= (std::size_t(1) << 31))
                throw Error("cuda backend: kept sets too large for one segmented sort");
            const std::size_t padded = (K + p.chunk - 1) / p.chunk * p.chunk;
            p.stride = max_m;
            allocate(d.seg_begin, padded);
            allocate(d.seg_end, padded);
            d.seg_begin.zero(s);
            d.seg_end.zero(s);
            // one radix sort of slot-prefixed keys when every large kept set has one size (box
            // classes: about 1.5x faster on an H100), else the segmented sort
            p.large_radix = large_fixed ? 1 : 0;
            while ((1 << p.slot_bits) < p.chunk) ++p.slot_bits;
            for (int b = 0; b < 2; ++b) {
                if (p.large_radix)
                    allocate(d.keys64[b], p.chunk * max_m);
                else
                    allocate(d.keys[b], p.chunk * max_m);
                allocate(d.vals[b], p.chunk * max_m);
            }
            if (large_sampled) {
                p.target_stride = max_n;
                allocate(d.tseg_begin, padded);
                allocate(d.tseg_end, padded);
                d.tseg_begin.zero(s);
                d.tseg_end.zero(s);
                for (int b = 0; b < 2; ++b) {
                    allocate(d.tkeys[b], p.chunk * max_n);
                    allocate(d.tvals[b], p.chunk * max_n);
                }
                allocate(d.tproj, p.chunk * max_n);
                allocate(d.tsorted, p.chunk * max_n);
            }
        }

        p.x = points.x.data();
        p.adam_m = points.adam_m.data();
        p.adam_v = points.adam_v.data();
        if (o.rule == StepRule::Bounded) {
            p.weights = d.weights.data();
            p.velocity = points.velocity.data();
            p.back_offs = points.back_offs.data();
        }
        p.iterations = o.iterations;
        p.anneal_fraction = o.anneal;
        p.growth = o.growth;
        p.acc = d.acc.data();
        p.partial = d.partial.data();
        p.n = static_cast<int>(n);
        p.dim = points.dim;
        p.K = K;
        p.toroidal = scene.domain.boundary == Boundary::Toroidal ? 1 : 0;
        p.tile = scene.points.tile;
        p.spp = scene.points.spp;
        p.classes = static_cast<int>(setup.classes.size());
        p.cls = d.classes.data();
        p.class_cdf = d.class_cdf.data();
        p.instances = d.instances.data();
        p.picked = d.picked.data();
        p.plan = d.plan.data();
        p.state = state_.data();
        p.iteration = iteration_counter_.data();
        p.seed = o.seed;
        p.axis_probability = o.axis_probability;
        p.stratified = o.stratified_targets ? 1 : 0;
        p.max_gamma = o.offset_correction ? o.max_offset_correction : 1.0;
        p.offset_correction = o.offset_correction ? 1 : 0;
        p.unit_scale = o.offset_scale == OffsetScale::Unit ? 1 : 0;
        p.rule = point_step_rule(scene);
        if (large) {
            p.seg_begin = d.seg_begin.data();
            p.seg_end = d.seg_end.data();
            for (int b = 0; b < 2; ++b) {
                p.keys[b] = d.keys[b].data();
                p.keys64[b] = d.keys64[b].data();
                p.vals[b] = d.vals[b].data();
            }
            if (large_sampled) {
                p.tseg_begin = d.tseg_begin.data();
                p.tseg_end = d.tseg_end.data();
                for (int b = 0; b < 2; ++b) {
                    p.tkeys[b] = d.tkeys[b].data();
                    p.tvals[b] = d.tvals[b].data();
                }
                p.tproj = d.tproj.data();
                p.tsorted = d.tsorted.data();
            }
            d.sort_temp_bytes = gpu::segmented_sort_temp_bytes(p);
            allocate(d.sort_temp, d.sort_temp_bytes);
        }
    }

    void build_graphs(DeviceScene& d) {
        cudaStream_t s = stream_.get();
        device_step();
        d.graph_one.capture(s, [&] {
            gpu::enqueue_iteration(d.params, d.shape, d.sort_temp.data(), d.sort_temp_bytes, s);
        });
        device_step();
        d.graph_many.capture(s, [&] {
            for (int i = 0; i < kIterationsPerGraph; ++i)
                gpu::enqueue_iteration(d.params, d.shape, d.sort_temp.data(), d.sort_temp_bytes, s);
        });
    }

    Scene scene_;
    std::string device_name_;
    gpu::Stream stream_;
    mutable gpu::SpectrumWorkspace spectrum_workspace_;  // live spectra of the device points
    std::uint64_t iteration_ = 0;
    DensityImageCache images_;  // live edits keep their loaded images
    gpu::TierLimits tier_limits_;

    DeviceBuffer<unsigned long long> iteration_counter_;
    DeviceBuffer<gpu::IterationState> state_;
    std::unique_ptr<DevicePoints> points_;
    std::unique_ptr<DeviceScene> device_;
};

}  // namespace

void cuda_testing::set_shared_memory_limit(int bytes) { g_shared_memory_limit = bytes; }
void cuda_testing::fail_set_scene_at(int step) { g_fail_at = step; }
int cuda_testing::set_scene_steps() { return g_steps_taken; }

std::unique_ptr<Optimizer> make_cuda_optimizer(const Scene& scene) {
    const CudaDeviceCheck& device = cuda_device_check();
    if (!device.usable)
        throw Error("backend cuda: " +
                    (device.problem.empty() ? "no CUDA device is present" : device.problem) +
                    " (use --backend cpu or auto)");
    return std::make_unique<CudaOptimizerImpl>(scene);
}

}  // namespace fsot
