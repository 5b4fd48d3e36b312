// The CUDA optimizer: scene tables and points on the device, one iteration captured as a CUDA
// graph and replayed; the host sees the points only when it asks for them.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "core/class_members.h"
#include "core/error.h"
#include "core/optimizer.h"
#include "core/target_distribution.h"
#include "gpu/cuda_check.cuh"
#include "gpu/cuda_optimizer.h"
#include "gpu/cuda_spectrum.cuh"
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

class CudaOptimizerImpl final : public CudaOptimizer {
public:
    explicit CudaOptimizerImpl(const Scene& scene) {
        FSOT_CUDA_CHECK(cudaSetDevice(0));
        cudaDeviceProp prop{};
        FSOT_CUDA_CHECK(cudaGetDeviceProperties(&prop, 0));
        device_name_ = prop.name;
        gpu::configure_kernels();
        iteration_counter_.resize(1);
        iteration_counter_.zero(stream_.get());
        state_.resize(1);
        state_.zero(stream_.get());
        set_scene(scene);
    }

    ~CudaOptimizerImpl() override { cudaStreamSynchronize(stream_.get()); }

    void set_scene(const Scene& scene) override {
        scene.validate();
        // The same active classes, in the same order, as the CPU optimizer.
        std::vector<ClassMembers> members;
        std::vector<TargetDistribution> targets;
        std::vector<double> class_cdf;
        double total = 0;
        for (std::size_t t = 0; t < scene.classes.size(); ++t) {
            const ClassSpec& c = scene.classes[t];
            if (c.weight <= 0) continue;
            ClassMembers m = build_class_members(scene, c);
            if (m.weight.empty()) continue;
            members.push_back(std::move(m));
            targets.push_back(TargetDistribution::build(c.target, scene.domain.dim, scene.base_dir,
                                                        "classes[" + std::to_string(t) + "].target", &images_));
            total += c.weight;
            class_cdf.push_back(total);
        }
        if (members.empty()) throw Error("classes: no class with a positive weight selects any point");
        if (scene.points.count > (std::size_t(1) << 30))
            throw Error("points.count: the CUDA backend takes at most 2^30 points");

        stream_.sync();
        graph_one_.reset();
        graph_many_.reset();
        const bool keep = n_ == scene.points.count && dim_ == scene.domain.dim;
        scene_ = scene;
        n_ = scene.points.count;
        dim_ = scene.domain.dim;
        upload_tables(members, targets, class_cdf);
        allocate_work(members);
        if (!keep) {
            reset(scene.optimizer.seed);
        }
        build_graphs();
    }

    void set_points(const PointSet& p) override {
        if (p.size() != n_ || p.dim != dim_)
            throw Error("initial points: " + std::to_string(p.size()) + " points of dimension " +
                        std::to_string(p.dim) + ", the scene has " + std::to_string(n_) +
                        " of dimension " + std::to_string(dim_));
        stream_.sync();
        x_.upload(p.coords, stream_.get());
        adam_m_.zero(stream_.get());
        adam_v_.zero(stream_.get());
        stream_.sync();
    }

    void reset(std::uint64_t seed) override {
        set_points(white_noise(n_, dim_, seed));
        iteration_ = 0;
        iteration_counter_.zero(stream_.get());
        state_.zero(stream_.get());
        stream_.sync();
    }

    // Queues the iterations' graph launches and returns; finish() waits for them.
    void step(int iterations) override {
        if (iterations <= 0) return;
        int left = iterations;
        while (left >= kIterationsPerGraph) {
            graph_many_.launch(stream_.get());
            left -= kIterationsPerGraph;
        }
        while (left-- > 0) graph_one_.launch(stream_.get());
        iteration_ += static_cast<std::uint64_t>(iterations);
    }

    void finish() override { stream_.sync(); }

    PointSet points() const override {
        PointSet out(n_, dim_);
        x_.download(out.coords.data(), out.coords.size(), stream_.get());
        return out;
    }

    std::uint64_t iteration() const override { return iteration_; }

    double last_displacement() const override {
        gpu::IterationState s{};
        state_.download(&s, 1, stream_.get());
        return s.displacement;
    }

    std::string description() const override { return "cuda (" + device_name_ + ")"; }

    const double* device_points() const override { return x_.data(); }
    std::size_t size() const override { return n_; }
    int dim() const override { return dim_; }

    void copy_xy_to_device(float* dst, std::size_t stride, int first) const override {
        if (first < 0 || first >= dim_) throw Error("copy_xy_to_device: no coordinate " + std::to_string(first));
        gpu::enqueue_copy_xy(x_.data(), static_cast<int>(n_), dim_, first, dst, stride, stream_.get());
        stream_.sync();
    }

    PowerSpectrum spectrum(const std::vector<std::size_t>& indices,
                           const SpectrumOptions& options) const override {
        if (indices.empty())
            return gpu::device_power_spectrum(x_.data(), dim_, nullptr, n_, options,
                                              spectrum_workspace_, stream_.get());
        std::vector<int> idx(indices.size());
        for (std::size_t k = 0; k < indices.size(); ++k) {
            if (indices[k] >= n_) throw Error("spectrum: point index out of range");
            idx[k] = static_cast<int>(indices[k]);
        }
        DeviceBuffer<int> d_idx;
        d_idx.upload(idx, stream_.get());
        return gpu::device_power_spectrum(x_.data(), dim_, d_idx.data(), idx.size(), options,
                                          spectrum_workspace_,
                                          stream_.get());
    }

private:
    void upload_tables(const std::vector<ClassMembers>& members,
                       const std::vector<TargetDistribution>& targets,
                       const std::vector<double>& class_cdf) {
        cudaStream_t s = stream_.get();
        class_buffers_.clear();
        class_buffers_.resize(members.size());
        std::vector<gpu::DeviceClass> classes(members.size());
        std::vector<std::uint32_t> instances;
        shape_ = gpu::LaunchShape{};
        targets_analytic_.clear();
        for (std::size_t t = 0; t < members.size(); ++t) {
            const ClassMembers& m = members[t];
            const TargetDistribution& target = targets[t];
            ClassBuffers& b = class_buffers_[t];
            gpu::DeviceClass& c = classes[t];
            b.weight.upload(m.weight, s);
            c.weight = b.weight.data();
            c.entries = static_cast<std::uint32_t>(m.weight.size());
            c.pixel = m.pixel ? 1 : 0;
            if (m.pixel) {
                b.dx.upload(m.dx, s);
                b.dy.upload(m.dy, s);
                c.dx = b.dx.data();
                c.dy = b.dy.data();
            } else {
                b.index.upload(m.index, s);
                c.index = b.index.data();
            }
            instances.push_back(m.instances);
            c.sampled = target.analytic() ? 0 : 1;
            targets_analytic_.push_back(target.analytic());
            if (c.sampled) {
                const auto& comps = target.components();
                std::vector<SamplerImage> images(comps.size());
                b.image_cdf.resize(comps.size());
                b.image_guide.resize(comps.size());
                for (std::size_t q = 0; q < comps.size(); ++q) {
                    if (!comps[q].image) continue;
                    const DensityImage& img = *comps[q].image;
                    b.image_cdf[q].upload(img.cdf, s);
                    b.image_guide[q].upload(img.guide, s);
                    images[q] = sampler_image(img, b.image_cdf[q].data(), b.image_guide[q].data());
                }
                b.component_cdf.upload(target.component_cdf(), s);
                b.images.upload(images, s);
                c.target.dim = dim_;
                c.target.components = static_cast<int>(comps.size());
                c.target.component_cdf = b.component_cdf.data();
                c.target.images = b.images.data();
                c.target.set_kronecker();
                // the CPU's pool: c times the class's largest kept set
                const std::size_t largest = m.weight.size() * (m.pixel ? scene_.points.spp : 1);
                const std::size_t P = static_cast<std::size_t>(
                    std::ceil(scene_.optimizer.target_oversampling * double(largest)));
                if (P >= (std::size_t(1) << 32)) throw Error("cuda backend: target pool too large");
                b.pool.resize(P * dim_);
                c.pool = b.pool.data();
                c.pool_size = static_cast<std::uint32_t>(P);
                shape_.pools.push_back({static_cast<int>(t), c.pool_size});
                shape_.sampled = true;
                stream_.sync();  // `images` and `cdf` leave scope
            }
        }
        classes_.upload(classes, s);
        class_cdf_.upload(class_cdf, s);
        instances_.upload(instances, s);
        stream_.sync();  // the host vectors above go out of scope
    }

    // Which kernels the scene's projections can need, and their working memory.
    void allocate_work(const std::vector<ClassMembers>& members) {
        const OptimizerSettings& o = scene_.optimizer;
        const int K = o.projections;
        std::size_t max_m = 0, max_n = 0;
        bool large = false, large_sampled = false, large_fixed = true;
        for (std::size_t t = 0; t < members.size(); ++t) {
            const ClassMembers& m = members[t];
            const std::size_t per = m.pixel ? static_cast<std::size_t>(scene_.points.spp) : 1;
            const std::size_t lo = m.kept_entries(std::nextafter(1.0, 0.0)) * per;
            const std::size_t hi = m.kept_entries(0.0) * per;
            const bool sampled = !targets_analytic_[t];
            auto samples = [&](std::size_t k) {
                return sampled ? static_cast<std::size_t>(std::ceil(o.target_oversampling * double(k))) : k;
            };
            const std::size_t size_lo = std::max<std::size_t>(1, samples(lo)), size_hi = samples(hi);
            std::size_t below = 0;
            for (int tier = 0; tier < gpu::kTierCount; ++tier) {
                const std::size_t cap = gpu::kTierCapacity[tier];
                if (size_lo <= cap && size_hi > below) shape_.tier_used[tier] = true;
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
        shape_.large = large;
        shape_.large_sampled = large_sampled;

        cudaStream_t s = stream_.get();
        const std::size_t coords = n_ * dim_;
        x_.resize(coords);
        adam_m_.resize(coords);
        adam_v_.resize(coords);
        acc_.resize(coords);
        plan_.resize(K);
        params_ = gpu::Params{};
        gpu::Params& p = params_;
        p.step_blocks = static_cast<int>(std::min<std::size_t>((n_ + 255) / 256, 1024));  // a thread per point
        partial_.resize(p.step_blocks);

        if (large) {
            p.chunk = std::min(K, kMaxChunk);
            // keep the chunk buffers within ~8 GiB
            const std::size_t per_projection = max_m * 16 + max_n * 32;
            while (p.chunk > 1 && std::size_t(p.chunk) * per_projection > (std::size_t(8) << 30)) p.chunk /= 2;
            if (std::size_t(p.chunk) * std::max(max_m, max_n) >= (std::size_t(1) << 31))
                throw Error("cuda backend: kept sets too large for one segmented sort");
            const std::size_t padded = (K + p.chunk - 1) / p.chunk * p.chunk;
            p.stride = max_m;
            seg_begin_.resize(padded);
            seg_end_.resize(padded);
            seg_begin_.zero(s);
            seg_end_.zero(s);
            p.large_radix = large_fixed ? 1 : 0;
            if (const char* e = std::getenv("FSOT_GPU_LARGE_SORT")) {  // benchmarks compare both
                if (std::string(e) == "segmented") p.large_radix = 0;
                if (std::string(e) == "radix") p.large_radix = 1;
            }
            while ((1 << p.slot_bits) < p.chunk) ++p.slot_bits;
            for (int b = 0; b < 2; ++b) {
                if (p.large_radix) keys64_[b].resize(p.chunk * max_m);
                else keys_[b].resize(p.chunk * max_m);
                vals_[b].resize(p.chunk * max_m);
            }
            if (large_sampled) {
                p.target_stride = max_n;
                tseg_begin_.resize(padded);
                tseg_end_.resize(padded);
                tseg_begin_.zero(s);
                tseg_end_.zero(s);
                for (int b = 0; b < 2; ++b) {
                    tkeys_[b].resize(p.chunk * max_n);
                    tvals_[b].resize(p.chunk * max_n);
                }
                tproj_.resize(p.chunk * max_n);
                tsorted_.resize(p.chunk * max_n);
            }
        }

        p.x = x_.data();
        p.acc = acc_.data();
        p.adam_m = adam_m_.data();
        p.adam_v = adam_v_.data();
        p.partial = partial_.data();
        p.n = static_cast<int>(n_);
        p.dim = dim_;
        p.K = K;
        p.toroidal = scene_.domain.boundary == Boundary::Toroidal ? 1 : 0;
        p.tile = scene_.points.tile;
        p.spp = scene_.points.spp;
        p.classes = static_cast<int>(members.size());
        p.cls = classes_.data();
        p.class_cdf = class_cdf_.data();
        p.instances = instances_.data();
        p.plan = plan_.data();
        p.state = state_.data();
        p.iteration = iteration_counter_.data();
        p.seed = o.seed;
        p.axis_probability = o.axis_probability;
        p.oversampling = o.target_oversampling;
        p.stratified = o.stratified_targets ? 1 : 0;
        p.max_gamma = o.offset_correction ? o.max_offset_correction : 1.0;
        p.offset_correction = o.offset_correction ? 1 : 0;
        p.unit_scale = o.offset_scale == OffsetScale::Unit ? 1 : 0;
        p.rule = point_step_rule(scene_);
        if (large) {
            p.seg_begin = seg_begin_.data();
            p.seg_end = seg_end_.data();
            for (int b = 0; b < 2; ++b) {
                p.keys[b] = keys_[b].data();
                p.keys64[b] = keys64_[b].data();
                p.vals[b] = vals_[b].data();
            }
            if (large_sampled) {
                p.tseg_begin = tseg_begin_.data();
                p.tseg_end = tseg_end_.data();
                for (int b = 0; b < 2; ++b) {
                    p.tkeys[b] = tkeys_[b].data();
                    p.tvals[b] = tvals_[b].data();
                }
                p.tproj = tproj_.data();
                p.tsorted = tsorted_.data();
            }
            sort_temp_bytes_ = gpu::segmented_sort_temp_bytes(p);
            sort_temp_.resize(sort_temp_bytes_);
        }
        stream_.sync();
    }

    void build_graphs() {
        cudaStream_t s = stream_.get();
        graph_one_.capture(s, [&] {
            gpu::enqueue_iteration(params_, shape_, sort_temp_.data(), sort_temp_bytes_, s);
        });
        graph_many_.capture(s, [&] {
            for (int i = 0; i < kIterationsPerGraph; ++i)
                gpu::enqueue_iteration(params_, shape_, sort_temp_.data(), sort_temp_bytes_, s);
        });
    }

    Scene scene_;
    std::string device_name_;
    gpu::Stream stream_;
    mutable gpu::SpectrumWorkspace spectrum_workspace_;  // live spectra of the device points
    std::size_t n_ = 0;
    int dim_ = 0;
    std::uint64_t iteration_ = 0;
    std::vector<bool> targets_analytic_;
    DensityImageCache images_;  // live edits keep their loaded images

    std::vector<ClassBuffers> class_buffers_;
    DeviceBuffer<gpu::DeviceClass> classes_;
    DeviceBuffer<double> class_cdf_;
    DeviceBuffer<std::uint32_t> instances_;

    DeviceBuffer<double> x_, adam_m_, adam_v_, partial_;
    DeviceBuffer<unsigned long long> acc_, iteration_counter_;
    DeviceBuffer<gpu::Plan> plan_;
    DeviceBuffer<gpu::IterationState> state_;

    DeviceBuffer<int> seg_begin_, seg_end_, tseg_begin_, tseg_end_;
    DeviceBuffer<std::uint32_t> keys_[2], vals_[2], tkeys_[2], tvals_[2];
    DeviceBuffer<unsigned long long> keys64_[2];
    DeviceBuffer<double> tproj_, tsorted_;
    DeviceBuffer<unsigned char> sort_temp_;
    std::size_t sort_temp_bytes_ = 0;

    gpu::Params params_;
    gpu::LaunchShape shape_;
    gpu::Graph graph_one_, graph_many_;
};

}  // namespace

std::unique_ptr<Optimizer> make_cuda_optimizer(const Scene& scene) {
    std::string name;
    if (!cuda_device_present(&name))
        throw Error("backend cuda: no CUDA device is present (use --backend cpu or auto)");
    return std::make_unique<CudaOptimizerImpl>(scene);
}

}  // namespace fsot
