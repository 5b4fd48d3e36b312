// The GPU power spectrum against a direct sum, and the live spectrum of the CUDA optimizer's
// device-resident points against the same spectrum of a host copy.
#include <cmath>
#include <complex>

#include "app/backend/backend.h"
#include "core/error.h"
#include "core/numbers.h"
#include "core/presets.h"
#include "tests/catch.h"
#include "tests/gpu_test_support.h"
#ifdef FSOT_HAVE_CUDA
#include "gpu/cuda_optimizer.h"
#endif

using namespace fsot;

TEST_CASE("gpu: power spectrum equals the direct sum", "[gpu]") {
    FSOT_REQUIRE_GPU_OR_SKIP();
#ifdef FSOT_HAVE_CUDA
    PointSet p = white_noise(300, 3, 99);
    SpectrumOptions o;
    o.radius = 20;
    PowerSpectrum s = cuda_power_spectrum(p, o);
    REQUIRE(s.radius == 20);
    REQUIRE(s.points == 300);
    REQUIRE(s.power.size() == 41u * 41u);
    double worst = 0;
    for (int ky = -20; ky <= 20; ++ky)
        for (int kx = -20; kx <= 20; ++kx) {
            std::complex<double> sum = 0;
            for (std::size_t i = 0; i < p.size(); ++i)
                sum += std::polar(1.0, -2 * kPi * (kx * p.at(i, 0) + ky * p.at(i, 1)));
            double ref = (kx == 0 && ky == 0) ? 0.0 : std::norm(sum) / 300.0;
            worst = std::max(worst, std::fabs(s.at(kx, ky) - ref));
        }
    CHECK(worst < 1e-9);
    o.remove_dc = false;
    CHECK(cuda_power_spectrum(p, o).at(0, 0) == Approx(300.0).epsilon(1e-12));
#endif
}

TEST_CASE("gpu: the GPU spectrum refuses the input the CPU spectrum refuses", "[gpu]") {
    FSOT_REQUIRE_GPU_OR_SKIP();
#ifdef FSOT_HAVE_CUDA
    const PointSet p = white_noise(50, 2, 7);
    for (int radius : {-1, kMaxSpectrumRadius + 1}) {
        INFO("radius " << radius);
        CHECK_THROWS_AS(power_spectrum(p, {radius, true}), Error);
        CHECK_THROWS_AS(cuda_power_spectrum(p, {radius, true}), Error);
    }
    CHECK_THROWS_AS(cuda_power_spectrum(white_noise(50, 1, 7)), Error);
    CHECK(cuda_power_spectrum(p).radius == power_spectrum(p).radius);
#endif
}

TEST_CASE("gpu: live spectra of device points equal spectra of the host copy", "[gpu]") {
    FSOT_REQUIRE_GPU_OR_SKIP();
#ifdef FSOT_HAVE_CUDA
    Scene s = make_preset("two-class");
    s.optimizer.backend = BackendChoice::Cuda;
    s.optimizer.projections = 16;
    auto opt = make_optimizer(s);
    opt->step(10);
    auto* cuda = dynamic_cast<CudaOptimizer*>(opt.get());
    REQUIRE(cuda != nullptr);
    CHECK(cuda->size() == 1024);
    CHECK(cuda->dim() == 2);
    CHECK(cuda->device_points() != nullptr);
    std::vector<std::size_t> half;
    PointSet host = opt->points(), sub(512, 2);
    for (std::size_t i = 0; i < 512; ++i) {
        half.push_back(2 * i);
        sub.at(i, 0) = host.at(2 * i, 0);
        sub.at(i, 1) = host.at(2 * i, 1);
    }
    SpectrumOptions o;
    o.radius = 24;
    PowerSpectrum live = cuda->spectrum(half, o), copy = cuda_power_spectrum(sub, o);
    REQUIRE(live.power.size() == copy.power.size());
    for (std::size_t k = 0; k < live.power.size(); ++k)
        CHECK(live.power[k] == Approx(copy.power[k]).margin(1e-9));
    PowerSpectrum all = cuda->spectrum({}, o);
    CHECK(all.points == 1024);
#endif
}

TEST_CASE("power spectra on the best device equal the CPU's", "[gpu]") {
    SpectrumOptions o;
    o.radius = 30;
    std::string used;
    // Below the threshold: the CPU, GPU or not.
    power_spectrum_on_best_device(white_noise(500, 2, 3), o, &used);
    CHECK(used == "cpu");
    PointSet p = white_noise(kGpuSpectrumMinPoints, 2, 3);
    PowerSpectrum a = power_spectrum_on_best_device(p, o, &used), b = power_spectrum(p, o);
    INFO("device: " << used);
    CHECK(used == (cuda_available() ? "cuda" : "cpu"));
    REQUIRE(a.power.size() == b.power.size());
    double worst = 0;
    for (std::size_t k = 0; k < a.power.size(); ++k)
        worst = std::max(worst, std::fabs(a.power[k] - b.power[k]));
    CHECK(worst < 1e-9);
    std::printf("spectrum on %s: largest difference from the CPU's %.2e\n", used.c_str(), worst);
}
