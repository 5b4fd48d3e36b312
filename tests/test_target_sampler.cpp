// TargetSampler (core/target_sampler.h) over arrays built by hand, as the CUDA backend builds
// them on the device, against TargetDistribution::sampler() (the CPU's): the same samples, bit
// for bit, from the same generators.
#include <algorithm>
#include <string>
#include <utility>
#include <unistd.h>
#include <vector>

#include "core/image.h"
#include "core/target_distribution.h"
#include "core/target_sampler.h"
#include "tests/catch.h"

using namespace fsot;

TEST_CASE("a TargetSampler over copied arrays draws what TargetDistribution draws") {
    const std::string path = "/tmp/fsot_sampler_test_" + std::to_string(::getpid()) + ".pgm";
    const int w = 13, h = 9;
    std::vector<unsigned char> px(w * h);
    for (int i = 0; i < w * h; ++i) px[i] = static_cast<unsigned char>((i * 37) % 251);
    px[5] = 0;  // an empty pixel
    write_image_8bit(path, w, h, 1, px);

    TargetSpec mix;
    mix.kind = TargetKind::Mixture;
    mix.components.push_back({1.0, TargetSpec::image(path)});
    mix.components.push_back({1.0, TargetSpec::uniform()});
    mix.components.push_back({2.0, TargetSpec::image(path, ImageChannel::Luminance, true, 1.5)});
    for (const TargetSpec& spec : {TargetSpec::image(path), mix})
        for (int dim : {2, 3, 5}) {
            TargetDistribution t = TargetDistribution::build(spec, dim, "", "target");
            // copies of every array, as the CUDA backend uploads them
            std::vector<std::vector<double>> cdfs;
            std::vector<std::vector<std::uint32_t>> guides;
            for (const auto& c : t.components()) {
                cdfs.push_back(c.image ? c.image->cdf : std::vector<double>{});
                guides.push_back(c.image ? c.image->guide : std::vector<std::uint32_t>{});
            }
            std::vector<SamplerImage> images;
            for (std::size_t k = 0; k < t.components().size(); ++k)
                images.push_back(t.components()[k].image
                                     ? sampler_image(*t.components()[k].image, cdfs[k].data(), guides[k].data())
                                     : SamplerImage{});
            std::vector<double> cdf = t.component_cdf();
            const TargetSampler cpu = t.sampler();
            TargetSampler s;
            s.dim = dim;
            s.components = static_cast<int>(images.size());
            s.component_cdf = cdf.data();
            s.images = images.data();
            s.set_kronecker();
            double shift[8];
            pool_shift(5, 17, 2, dim, shift);
            int differ = 0;
            const std::size_t N = 3000;
            for (std::size_t q = 0; q < N; ++q) {
                double a[8], b[8];
                Philox r1 = pool_sample_rng(5, 17, 2, q), r2(5, stream_id(Stream::Target, 17), (std::uint64_t(2) << 40) | q);
                cpu.sample_stratified(r2, q, N, shift, a);
                s.sample_stratified(r1, q, N, shift, b);
                for (int j = 0; j < dim; ++j) differ += a[j] != b[j];
                Philox r3(9, 1, q), r4(9, 1, q);
                cpu.sample(r3, a);
                s.sample(r4, b);
                for (int j = 0; j < dim; ++j) differ += a[j] != b[j];
            }
            INFO("components " << images.size() << ", dim " << dim);
            CHECK(differ == 0);
        }
    std::remove(path.c_str());
}

TEST_CASE("image samples lie in the image's rectangle: [0,1] x [0,H/W] or [0,W/H] x [0,1]") {
    for (auto [w, h] : {std::pair{12, 4}, std::pair{3, 9}}) {
        const std::string path = "/tmp/fsot_sampler_aspect_" + std::to_string(::getpid()) + ".pgm";
        write_image_8bit(path, w, h, 1, std::vector<unsigned char>(std::size_t(w) * h, 200));
        TargetDistribution t = TargetDistribution::build(TargetSpec::image(path), 2, "", "target");
        const TargetSampler s = t.sampler();
        const double ex = double(w) / std::max(w, h), ey = double(h) / std::max(w, h);
        double max_x = 0, max_y = 0, mean_x = 0;
        Philox rng(3, 1, 0);
        const int N = 20000;
        for (int q = 0; q < N; ++q) {
            double x[2];
            s.sample(rng, x);
            max_x = std::max(max_x, x[0]);
            max_y = std::max(max_y, x[1]);
            mean_x += x[0] / N;
        }
        INFO(w << " x " << h);
        CHECK(max_x <= ex);
        CHECK(max_y <= ey);
        CHECK(max_x > 0.99 * ex);
        CHECK(max_y > 0.99 * ey);
        CHECK(mean_x == Approx(ex / 2).margin(0.01));
        std::remove(path.c_str());
    }
}
