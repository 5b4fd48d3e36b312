#include "app/backend/backend.h"

#include "core/error.h"
#include "core/label_swapping_optimizer.h"

#ifdef FSOT_HAVE_CUDA
#include "gpu/cuda_optimizer.h"
#endif

namespace fsot {

bool cuda_available(std::string* device_name) {
#ifdef FSOT_HAVE_CUDA
    return cuda_device_present(device_name);
#else
    (void)device_name;
    return false;
#endif
}

namespace {

std::unique_ptr<Optimizer> make_backend_optimizer(const Scene& scene, std::string* notice) {
    auto say = [&](const std::string& s) {
        if (notice) *notice = s;
    };
    switch (scene.optimizer.backend) {
    case BackendChoice::Cpu: say("backend cpu"); return make_cpu_optimizer(scene);
    case BackendChoice::Cuda: {
#ifdef FSOT_HAVE_CUDA
        auto optimizer =
            make_cuda_optimizer(scene);  // throws, naming the problem, without a usable device
        say("backend cuda: " + cuda_device_check().name);
        return optimizer;
#else
        throw Error("backend cuda: this build has no CUDA backend (use --backend cpu or auto)");
#endif
    }
    case BackendChoice::Auto:
    default: {
        std::string name;
        if (cuda_available(&name)) {
#ifdef FSOT_HAVE_CUDA
            say("backend auto: using CUDA device " + name);
            return make_cuda_optimizer(scene);
#endif
        }
#ifdef FSOT_HAVE_CUDA
        const std::string& problem = cuda_device_check().problem;
        say(problem.empty() ? "backend auto: no CUDA device found, using the CPU"
                            : "backend auto: " + problem + "; using the CPU");
#else
        say("backend auto: built without CUDA, using the CPU");
#endif
        return make_cpu_optimizer(scene);
    }
    }
}

}  // namespace

std::unique_ptr<Optimizer> make_optimizer(const Scene& scene, std::string* notice) {
    // the label swaps run on the host, after either backend's iterations
    return with_label_swaps(make_backend_optimizer(scene, notice), scene);
}

bool gpu_spectrum_pays(std::size_t points) {
    return points >= kGpuSpectrumMinPoints && cuda_available();
}

PowerSpectrum power_spectrum_on_best_device(const PointSet& points, const SpectrumOptions& options,
                                            std::string* used) {
#ifdef FSOT_HAVE_CUDA
    if (gpu_spectrum_pays(points.size())) {
        if (used) *used = "cuda";
        return cuda_power_spectrum(points, options);
    }
#endif
    if (used) *used = "cpu";
    return power_spectrum(points, options);
}

SpectrumFunction spectrum_function(const std::string& device, std::size_t points,
                                   std::string* used) {
    if (device != "auto" && device != "cpu" && device != "cuda")
        throw Error("--device: unknown device '" + device + "' (known: auto, cpu, cuda)");
    const bool gpu = device == "cuda" || (device == "auto" && gpu_spectrum_pays(points));
    if (device == "cuda" && !cuda_available())
        throw Error("--device cuda: no CUDA device is present or this build has no CUDA backend");
    if (used) *used = gpu ? "cuda" : "cpu";
#ifdef FSOT_HAVE_CUDA
    if (gpu)
        return
            [](const PointSet& p, const SpectrumOptions& o) { return cuda_power_spectrum(p, o); };
#endif
    return [](const PointSet& p, const SpectrumOptions& o) { return power_spectrum(p, o); };
}

bool runs_on_gpu(const Optimizer& optimizer) {
#ifdef FSOT_HAVE_CUDA
    return dynamic_cast<const CudaOptimizer*>(&backend_optimizer(optimizer)) != nullptr;
#else
    (void)optimizer;
    return false;
#endif
}

}  // namespace fsot
