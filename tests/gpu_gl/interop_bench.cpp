#include "tests/gpu_gl/interop_bench.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

#include "app/backend/backend.h"
#include "app/egl/egl_context.h"
#include "core/presets.h"
#include "gpu/cuda_optimizer.h"
#include "gpu/device_positions.h"
#include "gpu/gl_interop.h"
#include "ui/gl.h"

namespace fsot::test {
namespace {

template <class F>
double median_ms(int repeats, F&& f) {
    std::vector<double> t;
    for (int r = 0; r < repeats; ++r) {
        auto start = std::chrono::steady_clock::now();
        f();
        t.push_back(
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                .count());
    }
    std::sort(t.begin(), t.end());
    return t[t.size() / 2];
}

}  // namespace

int interop_bench() {
    EglContext gl;
    std::string why;
    if (!gl.ok() || !gl_context_on_cuda_device(&why)) {
        std::fprintf(stderr, "interop bench: %s\n", gl.ok() ? why.c_str() : gl.why_not().c_str());
        return 1;
    }
    std::string device;
    cuda_available(&device);
    std::printf("Card: %s; GL renderer: %s (headless EGL). Median of 30, glFinish included.\n\n",
                device.c_str(), gl.renderer().c_str());
    std::printf(
        "| points | host path ms (download, convert, glBufferSubData) | interop ms (device copy, "
        "map, copy, unmap) | host / interop |\n");
    std::printf("| ---: | ---: | ---: | ---: |\n");
    for (std::size_t n : {std::size_t(4096), std::size_t(262144), std::size_t(1048576)}) {
        Scene s = make_preset("blue-noise");
        s.points.count = n;
        s.optimizer.backend = BackendChoice::Cuda;
        auto opt = make_optimizer(s);
        opt->step(2);
        opt->finish();
        const auto& cuda = dynamic_cast<const CudaOptimizer&>(*opt);
        GLuint buffer = 0;
        glGenBuffers(1, &buffer);
        glBindBuffer(GL_ARRAY_BUFFER, buffer);
        glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(n * 8), nullptr, GL_STREAM_DRAW);
        std::vector<float> staging(n * 2);
        const double host = median_ms(30, [&] {
            PointSet p = opt->points();
            for (std::size_t i = 0; i < n; ++i) {
                staging[2 * i] = float(p.at(i, 0));
                staging[2 * i + 1] = float(p.at(i, 1));
            }
            glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(n * 8), nullptr, GL_STREAM_DRAW);
            glBufferSubData(GL_ARRAY_BUFFER, 0, GLsizeiptr(n * 8), staging.data());
            glFinish();
        });
        glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(n * 8), nullptr, GL_STREAM_DRAW);
        DevicePositionsPool pool;
        double device_ms = 0;
        {
            GlBufferInterop interop(buffer, n * 8);
            device_ms = median_ms(30, [&] {
                auto pos = pool.copy_from(cuda);
                interop.write(pos->data(), pos->bytes());
                glFinish();
            });
        }
        glBindBuffer(GL_ARRAY_BUFFER, 0);
        glDeleteBuffers(1, &buffer);
        std::printf("| %zu | %.3f | %.3f | %.1f |\n", n, host, device_ms, host / device_ms);
    }
    return 0;
}

}  // namespace fsot::test
