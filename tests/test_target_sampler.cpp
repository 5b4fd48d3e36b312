// TargetSampler (core/optimizer/target_sampler.h) from TargetDistribution::sampler(): image samples
// lie in the image's rectangle and fill it; the CPU's batched pool draws (target_pool.h) are its
// samples.
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "core/image.h"
#include "core/optimizer/target_pool.h"
#include "core/optimizer/target_sampler.h"
#include "core/philox.h"
#include "core/target_distribution.h"
#include "tests/catch.h"

using namespace fsot;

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

TEST_CASE("pools drawn in batches are the samples drawn one by one, bit for bit") {
    // A mixture of two images and a uniform component in 3D: every path of the sampler (pick,
    // guide, CDF walk, jitter or Kronecker positions, further coordinates), and pool sizes that
    // end inside a batch.
    const std::string path = "/tmp/fsot_sampler_pool_" + std::to_string(::getpid()) + ".pgm";
    std::vector<unsigned char> pixels(37 * 23);
    for (std::size_t i = 0; i < pixels.size(); ++i) pixels[i] = (i * 7919) % 13 == 0 ? 0 : i % 251;
    write_image_8bit(path, 37, 23, 1, pixels);
    TargetSpec mixture;
    mixture.kind = TargetKind::Mixture;
    mixture.components = {{0.5, TargetSpec::image(path)},
                          {0.3, TargetSpec::image(path, ImageChannel::Luminance, true)},
                          {0.2, TargetSpec::uniform()}};
    const TargetDistribution t = TargetDistribution::build(mixture, 3, "", "target");
    const TargetSampler s = t.sampler();
    for (bool stratified : {false, true}) {
        for (std::size_t N : {std::size_t(1), std::size_t(17), std::size_t(1000)}) {
            const double shift[3] = {0.25, 0.5, 0.125};
            std::vector<double> batched(N * 3), single(N * 3);
            draw_target_pool(s, stratified, 7, 11, 2, N, shift, 0, N / 3, batched.data());
            draw_target_pool(s, stratified, 7, 11, 2, N, shift, N / 3, N, batched.data());
            for (std::size_t q = 0; q < N; ++q) {
                Philox rng = pool_sample_rng(7, 11, 2, q);
                if (stratified)
                    s.sample_stratified(rng, q, N, shift, single.data() + q * 3);
                else
                    s.sample(rng, single.data() + q * 3);
            }
            INFO((stratified ? "stratified, " : "independent, ") << N << " samples");
            CHECK(batched == single);
        }
    }
    std::remove(path.c_str());
}

// The CPU optimizer computes a stratified one-component target's samples where a projection
// reads them when its draws read no table (Kronecker points: kronecker_pool_sample(), through
// draw_pool_sample(), which skips the uniform that picks nothing where it can): the pool's
// samples, bit for bit. A one-pixel image, a uniform target, a mixture of the two, and an image
// with tables.
TEST_CASE("pool samples drawn where read are the pool's samples, bit for bit") {
    const std::string path = "/tmp/fsot_sampler_pixel_" + std::to_string(::getpid()) + ".pgm";
    write_image_8bit(path, 1, 1, 1, {200});
    const std::string mixed = "/tmp/fsot_sampler_mixed_" + std::to_string(::getpid()) + ".pgm";
    write_image_8bit(mixed, 3, 2, 1, {0, 10, 200, 30, 255, 7});
    TargetSpec pixels;
    pixels.kind = TargetKind::Mixture;
    pixels.components = {{0.5, TargetSpec::image(path)}, {0.5, TargetSpec::uniform()}};
    struct Case {
        TargetSpec spec;
        int dim;
        bool no_table;
    };
    for (const Case& c :
         {Case{TargetSpec::image(path), 2, true}, Case{TargetSpec::uniform(), 3, true},
          Case{pixels, 3, true}, Case{TargetSpec::image(mixed), 2, false}}) {
        const TargetDistribution t = TargetDistribution::build(c.spec, c.dim, "", "target");
        const TargetSampler s = t.sampler();
        CHECK(draws_read_no_table(s) == c.no_table);
        const bool fixed_pixel = s.components == 1 && draws_read_no_table(s);
        for (bool stratified : {false, true}) {
            CHECK(pool_samples_are_kronecker(s, stratified) == (stratified && fixed_pixel));
            const std::size_t N = 100;
            const double shift[3] = {0.25, 0.5, 0.125};
            std::vector<double> pool(N * c.dim), drawn(N * c.dim);
            draw_target_pool(s, stratified, 7, 11, 2, N, shift, 0, N, pool.data());
            for (std::size_t q = 0; q < N; ++q)
                draw_pool_sample(s, stratified, fixed_pixel, 7, 11, 2, N, shift, q,
                                 drawn.data() + q * c.dim);
            INFO(c.dim << "D, " << s.components << " components, "
                       << (stratified ? "stratified" : "independent"));
            CHECK(drawn == pool);
        }
    }
    std::remove(path.c_str());
    std::remove(mixed.c_str());
}
