// GPU power spectrum: S(kx, ky) = sum_j exp(-2 pi i (kx x_j + ky y_j)) factors into
// sum_j A(kx, j) B(ky, j) with A(kx, j) = exp(-2 pi i kx x_j) and B(ky, j) = exp(-2 pi i ky y_j),
// so the whole grid is one complex matrix product S = A B^T (cuBLAS ZGEMM, double precision: on
// Hopper it runs on the FP64 tensor cores, as fast as single-precision complex SIMT). P is real
// and even (P(-k) = P(k)), so only kx >= 0 is computed. Points go through in chunks so the phasor
// tables stay within a fixed memory budget.
#include <cuComplex.h>

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/point_set.h"
#include "gpu/cublas_library.cuh"
#include "gpu/cuda_check.cuh"
#include "gpu/cuda_optimizer.h"
#include "gpu/cuda_spectrum.cuh"
#include "gpu/device_buffer.cuh"

namespace fsot::gpu {
namespace {

const char* cublas_status_name(cublasStatus_t s) {
    switch (s) {
    case CUBLAS_STATUS_NOT_INITIALIZED: return "CUBLAS_STATUS_NOT_INITIALIZED";
    case CUBLAS_STATUS_ALLOC_FAILED: return "CUBLAS_STATUS_ALLOC_FAILED";
    case CUBLAS_STATUS_INVALID_VALUE: return "CUBLAS_STATUS_INVALID_VALUE";
    case CUBLAS_STATUS_ARCH_MISMATCH: return "CUBLAS_STATUS_ARCH_MISMATCH";
    case CUBLAS_STATUS_EXECUTION_FAILED: return "CUBLAS_STATUS_EXECUTION_FAILED";
    case CUBLAS_STATUS_INTERNAL_ERROR: return "CUBLAS_STATUS_INTERNAL_ERROR";
    case CUBLAS_STATUS_NOT_SUPPORTED: return "CUBLAS_STATUS_NOT_SUPPORTED";
    default: return "cuBLAS error";
    }
}

#define FSOT_CUBLAS_CHECK(call)                                                    \
    do {                                                                           \
        cublasStatus_t st_ = (call);                                               \
        if (st_ != CUBLAS_STATUS_SUCCESS)                                          \
            throw ::fsot::Error(std::string("cuBLAS error at ") + __FILE__ + ":" + \
                                std::to_string(__LINE__) + ": " #call ": " +       \
                                cublas_status_name(st_));                          \
    } while (0)

class CublasHandle {
  public:
    CublasHandle() { FSOT_CUBLAS_CHECK(cublas_library().create(&h_)); }
    ~CublasHandle() {
        if (h_) cublas_library().destroy(h_);
    }
    CublasHandle(const CublasHandle&) = delete;
    CublasHandle& operator=(const CublasHandle&) = delete;
    cublasHandle_t get() const { return h_; }

  private:
    cublasHandle_t h_ = nullptr;
};

// Phasor tables for points [begin, begin + count) of the subset: column j of A holds
// exp(-2 pi i kx x_j) for kx = 0..R (R + 1 rows), column j of B exp(-2 pi i ky y_j) for
// ky = -R..R (W rows); column-major, as cuBLAS wants. The phase kx * x is reduced modulo 1 in
// double before the sine and cosine so large frequencies keep their accuracy.
__global__ void phasor_kernel(const double* points, int dim, const int* indices, std::size_t begin,
                              int count, int radius, cuDoubleComplex* a, cuDoubleComplex* b) {
    const int width = 2 * radius + 1, rows_a = radius + 1;
    const int j = blockIdx.y;
    if (j >= count) return;
    std::size_t p = begin + j;
    if (indices) p = static_cast<std::size_t>(indices[p]);
    const double x = points[p * dim], y = points[p * dim + 1];
    for (int r = blockIdx.x * blockDim.x + threadIdx.x; r < rows_a + width;
         r += gridDim.x * blockDim.x) {
        double phase;
        cuDoubleComplex* out;
        if (r < rows_a) {
            phase = r * x;
            out = a + static_cast<std::size_t>(j) * rows_a + r;
        } else {
            int ky = r - rows_a - radius;
            phase = ky * y;
            out = b + static_cast<std::size_t>(j) * width + (r - rows_a);
        }
        phase -= floor(phase);
        double s, c;
        sincospi(2.0 * phase, &s, &c);
        *out = make_cuDoubleComplex(c, -s);
    }
}

// P(kx, ky) = |S|^2 / m over the full grid from the kx >= 0 half; S is (R + 1) x W column-major.
__global__ void power_kernel(const cuDoubleComplex* s, int radius, double inv_m, bool remove_dc,
                             double* power) {
    const int width = 2 * radius + 1;
    const int idx = blockIdx.x * blockDim.x + threadIdx.x;
    if (idx >= width * width) return;
    int kx = idx % width - radius, ky = idx / width - radius;
    if (kx < 0) {
        kx = -kx;
        ky = -ky;
    }
    cuDoubleComplex v = s[static_cast<std::size_t>(ky + radius) * (radius + 1) + kx];
    double p = (v.x * v.x + v.y * v.y) * inv_m;
    if (remove_dc && kx == 0 && ky == 0) p = 0;
    power[idx] = p;
}

template <class T>
void grow(DeviceBuffer<T>& buffer, std::size_t count) {
    if (buffer.size() < count) buffer.resize(count);
}

}  // namespace

struct SpectrumWorkspace::Buffers {
    CublasHandle handle;
    DeviceBuffer<cuDoubleComplex> a, b, s;
    DeviceBuffer<double> power, points;
};

SpectrumWorkspace::SpectrumWorkspace() = default;
SpectrumWorkspace::~SpectrumWorkspace() = default;

SpectrumWorkspace::Buffers& SpectrumWorkspace::buffers() {
    if (!buffers_) buffers_ = std::make_unique<Buffers>();
    return *buffers_;
}

PowerSpectrum device_power_spectrum(const double* d_points, int dim, const int* d_indices,
                                    std::size_t m, const SpectrumOptions& options,
                                    SpectrumWorkspace& workspace, cudaStream_t stream) {
    const int radius = spectrum_radius(dim, m, options);
    const int width = 2 * radius + 1, rows_a = radius + 1;

    // Phasor tables of at most ~256 MiB per chunk.
    const std::size_t per_point =
        static_cast<std::size_t>(rows_a + width) * sizeof(cuDoubleComplex);
    const std::size_t chunk = std::max<std::size_t>(
        1, std::min<std::size_t>({m, (std::size_t(256) << 20) / per_point, 65535}));
    SpectrumWorkspace::Buffers& w = workspace.buffers();
    grow(w.a, chunk * rows_a);
    grow(w.b, chunk * width);
    grow(w.s, std::size_t(rows_a) * width);
    grow(w.power, std::size_t(width) * width);
    FSOT_CUBLAS_CHECK(cublas_library().set_stream(w.handle.get(), stream));
    const cuDoubleComplex one = make_cuDoubleComplex(1, 0), zero = make_cuDoubleComplex(0, 0);
    for (std::size_t begin = 0; begin < m; begin += chunk) {
        const int count = static_cast<int>(std::min(chunk, m - begin));
        const int threads = 128;
        dim3 grid(std::min((rows_a + width + threads - 1) / threads, 64), count);
        phasor_kernel<<<grid, threads, 0, stream>>>(d_points, dim, d_indices, begin, count, radius,
                                                    w.a.data(), w.b.data());
        FSOT_CUDA_CHECK_LAUNCH();
        FSOT_CUBLAS_CHECK(cublas_library().zgemm(
            w.handle.get(), CUBLAS_OP_N, CUBLAS_OP_T, rows_a, width, count, &one, w.a.data(),
            rows_a, w.b.data(), width, begin == 0 ? &zero : &one, w.s.data(), rows_a));
    }
    const int cells = width * width;
    power_kernel<<<(cells + 255) / 256, 256, 0, stream>>>(w.s.data(), radius, 1.0 / double(m),
                                                          options.remove_dc, w.power.data());
    FSOT_CUDA_CHECK_LAUNCH();

    PowerSpectrum out;
    out.radius = radius;
    out.points = m;
    out.power.resize(cells);
    w.power.download(out.power.data(), cells, stream);
    return out;
}

}  // namespace fsot::gpu

namespace fsot {

PowerSpectrum cuda_power_spectrum(const PointSet& points, const SpectrumOptions& options) {
    if (!cuda_device_present(nullptr))
        throw Error("cuda power spectrum: no CUDA device is present");
    spectrum_radius(points.dim, points.size(),
                    options);  // refuses what the CPU refuses, before any upload
    // One stream and workspace per calling thread (the studio's spectrum worker, the CLI),
    // reused by every later call on it.
    thread_local gpu::Stream stream;
    thread_local gpu::SpectrumWorkspace workspace;
    gpu::DeviceBuffer<double>& d_points = workspace.buffers().points;
    gpu::grow(d_points, points.coords.size());
    FSOT_CUDA_CHECK(cudaMemcpyAsync(d_points.data(), points.coords.data(),
                                    points.coords.size() * sizeof(double), cudaMemcpyHostToDevice,
                                    stream.get()));
    return gpu::device_power_spectrum(d_points.data(), points.dim, nullptr, points.size(), options,
                                      workspace, stream.get());
}

}  // namespace fsot
