// TargetSampler (core/optimizer/target_sampler.h) from TargetDistribution::sampler(): image samples
// lie in the image's rectangle and fill it.
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "core/image.h"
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
