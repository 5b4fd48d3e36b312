// The device check's verdict (gpu/cuda_device.cu), on facts given by hand: it runs without a GPU,
// in every build that has the CUDA backend.
#ifdef FSOT_HAVE_CUDA
#include <string>

#include "gpu/cuda_optimizer.h"
#include "tests/catch.h"

using namespace fsot;

TEST_CASE(
    "the device check refuses old cards and cards this build has no kernel image for, saying why") {
    const CudaDeviceCheck ok = judge_cuda_device("NVIDIA H100", 9, 0, "");
    CHECK(ok.usable);
    CHECK(ok.problem.empty());
    CHECK(ok.name == "NVIDIA H100");

    const CudaDeviceCheck old = judge_cuda_device("Tesla P100", 6, 0, "");
    CHECK(!old.usable);
    CHECK(old.problem.find("Tesla P100") != std::string::npos);
    CHECK(old.problem.find("6.0") != std::string::npos);
    CHECK(old.problem.find("7.0") != std::string::npos);

    const CudaDeviceCheck no_image =
        judge_cuda_device("NVIDIA A100", 8, 0, "no kernel image is available");
    CHECK(!no_image.usable);
    CHECK(no_image.problem.find("8.0") != std::string::npos);
    CHECK(no_image.problem.find("no kernel image") != std::string::npos);
    CHECK(no_image.problem.find(cuda_built_architectures()) != std::string::npos);
    CHECK(no_image.problem.find('\n') == std::string::npos);
}
#endif
