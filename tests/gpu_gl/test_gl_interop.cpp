// CUDA-OpenGL interop (gpu/gl_interop.h, gpu/device_positions.h) in a headless EGL context:
// on a GPU machine the CUDA backend's points must reach a GL buffer bit for bit; on a machine
// whose GL is not on a CUDA device (CI: Mesa) registration must fail with a clear error, which
// is what the studio falls back to the host path on.
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "app/backend/backend.h"
#include "app/egl/egl_context.h"
#include "core/error.h"
#include "core/presets.h"
#include "gpu/cuda_optimizer.h"
#include "gpu/device_positions.h"
#include "gpu/gl_interop.h"
#include "tests/catch.h"
#include "tests/gpu_test_support.h"
#include "ui/gl.h"

using namespace fsot;

namespace {

std::unique_ptr<Optimizer> cuda_optimizer(std::size_t n, int dim, int iterations) {
    Scene s = make_preset("blue-noise");
    s.points.count = n;
    s.domain.dim = dim;
    s.optimizer.backend = BackendChoice::Cuda;
    auto opt = make_optimizer(s);
    opt->step(iterations);
    return opt;
}

std::vector<float> read_buffer(GLuint buffer, std::size_t floats) {
    std::vector<float> out(floats);
    glBindBuffer(GL_ARRAY_BUFFER, buffer);
    glGetBufferSubData(GL_ARRAY_BUFFER, 0, GLsizeiptr(floats * sizeof(float)), out.data());
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    return out;
}

GLuint make_buffer(std::size_t bytes) {
    GLuint b = 0;
    glGenBuffers(1, &b);
    glBindBuffer(GL_ARRAY_BUFFER, b);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(bytes), nullptr, GL_STREAM_DRAW);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    return b;
}

// The floats a host upload would have written (ui/point_buffer.cpp).
std::vector<float> host_floats(const PointSet& p) {
    std::vector<float> v(p.size() * 2);
    for (std::size_t i = 0; i < p.size(); ++i) {
        v[2 * i] = float(p.at(i, 0));
        v[2 * i + 1] = p.dim > 1 ? float(p.at(i, 1)) : 0.5f;
    }
    return v;
}

}  // namespace

TEST_CASE("interop writes the CUDA optimizer's points into a GL buffer", "[gpu][interop]") {
    FSOT_REQUIRE_GPU_OR_SKIP();
    EglContext gl;
    INFO("EGL: " << gl.why_not());
    REQUIRE(gl.ok());
    INFO("GL renderer: " << gl.renderer());
    std::string why;
    REQUIRE(gl_context_on_cuda_device(&why));

    for (int dim : {1, 2, 3}) {
        auto opt = cuda_optimizer(3000, dim, 20);
        const auto& cuda = dynamic_cast<const CudaOptimizer&>(*opt);
        DevicePositionsPool pool;
        auto positions = pool.copy_from(cuda);
        REQUIRE(positions->size() == 3000);
        const GLuint buffer = make_buffer(positions->bytes());
        {
            GlBufferInterop interop(buffer, positions->bytes());
            interop.write(positions->data(), positions->bytes());
            // Bit for bit what the host path uploads (a 1D set on y = 0.5).
            CHECK(read_buffer(buffer, 6000) == host_floats(opt->points()));
            CHECK_THROWS_AS(interop.write(positions->data(), positions->bytes() + 8), Error);
        }
        glDeleteBuffers(1, &buffer);
    }
}

TEST_CASE("interop registration follows the buffer's storage", "[gpu][interop]") {
    FSOT_REQUIRE_GPU_OR_SKIP();
    EglContext gl;
    REQUIRE(gl.ok());
    auto small = cuda_optimizer(1000, 2, 5), large = cuda_optimizer(5000, 2, 5);
    DevicePositionsPool pool;
    const GLuint buffer = make_buffer(1000 * 8);
    auto interop = std::make_unique<GlBufferInterop>(buffer, 1000 * 8);
    interop->write(pool.copy_from(dynamic_cast<const CudaOptimizer&>(*small))->data(), 1000 * 8);
    CHECK(read_buffer(buffer, 2000) == host_floats(small->points()));
    // New storage (as PointBuffer::resize makes): registered anew, then written.
    glBindBuffer(GL_ARRAY_BUFFER, buffer);
    glBufferData(GL_ARRAY_BUFFER, 5000 * 8, nullptr, GL_STREAM_DRAW);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    interop = std::make_unique<GlBufferInterop>(buffer, 5000 * 8);
    interop->write(pool.copy_from(dynamic_cast<const CudaOptimizer&>(*large))->data(), 5000 * 8);
    CHECK(read_buffer(buffer, 10000) == host_floats(large->points()));
    interop.reset();
    glDeleteBuffers(1, &buffer);
}

TEST_CASE("the device positions pool reuses only buffers nobody holds", "[gpu][interop]") {
    FSOT_REQUIRE_GPU_OR_SKIP();
    auto opt = cuda_optimizer(2048, 2, 3);
    const auto& cuda = dynamic_cast<const CudaOptimizer&>(*opt);
    DevicePositionsPool pool;
    auto first = pool.copy_from(cuda);
    const float* first_data = first->data();
    auto second = pool.copy_from(cuda);  // `first` is held: a new buffer
    CHECK(second->data() != first_data);
    first.reset();
    opt->step(2);
    auto third = pool.copy_from(cuda);  // `first`'s buffer is free again: reused, refreshed
    CHECK(third->data() == first_data);
    EglContext gl;
    REQUIRE(gl.ok());
    const GLuint buffer = make_buffer(third->bytes());
    {
        GlBufferInterop interop(buffer, third->bytes());
        interop.write(third->data(), third->bytes());
    }
    CHECK(read_buffer(buffer, 2048 * 2) == host_floats(opt->points()));
    glDeleteBuffers(1, &buffer);
}

TEST_CASE("interop refuses a GL context that is not on a CUDA device", "[interop]") {
    EglContext gl;
    if (!gl.ok()) {
        WARN("skipped: no headless OpenGL context here (" << gl.why_not() << ")");
        return;
    }
    std::string why;
    if (gl_context_on_cuda_device(&why)) {
        WARN("skipped: this context (" << gl.renderer() << ") is on the CUDA device");
        return;
    }
    INFO("GL renderer: " << gl.renderer() << "; why: " << why);
    CHECK(!why.empty());
    const GLuint buffer = make_buffer(64);
    try {
        GlBufferInterop interop(buffer, 64);
        FAIL("registration of a non-CUDA GL buffer succeeded");
    } catch (const Error& e) {
        CHECK(std::string(e.what()).find("CUDA cannot write OpenGL buffer") != std::string::npos);
    }
    glDeleteBuffers(1, &buffer);
}
