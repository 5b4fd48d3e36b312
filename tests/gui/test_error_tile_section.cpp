// The data side of an error tile's section in the Spectra panel: what the spectrum worker
// computes for it (core/analysis/error_tile_check.h, against the optimizer's white-noise start),
// the colours its error images are drawn in, and the sections an error tile gets.
#include <memory>

#include "app/studio/error_image_rgba.h"
#include "app/studio/spectrum_worker.h"
#include "core/analysis/error_tile_files.h"
#include "core/error_tile_scene.h"
#include "core/presets.h"
#include "tests/catch.h"
#include "ui/spectra_panel.h"

using namespace fsot;
using namespace fsot::studio;

namespace {

std::shared_ptr<const PointSnapshot> snapshot(const PointSet& points, std::uint64_t sequence) {
    auto s = std::make_shared<PointSnapshot>();
    s->points = points;
    s->count = points.size();
    s->sequence = sequence;
    s->iteration = sequence * 10;
    s->scene_revision = 1;
    return s;
}

}  // namespace

TEST_CASE(
    "an error tile's section: the test integrand with the tile and with the optimizer's start") {
    auto scene = std::make_shared<const Scene>(make_preset("error-tile-64"));
    REQUIRE(is_error_tile(*scene));
    CHECK_FALSE(is_error_tile(make_preset("two-class")));
    const PointSet start = white_noise(scene->points.count, 2, scene->optimizer.seed);
    const PointSet other = white_noise(scene->points.count, 2, 7);
    SpectrumWorker worker;
    worker.set_interval(0);
    SpectrumJob job{1, SubsetSpec{}, 1.5, TestIntegrand::Edge};
    worker.update({job}, snapshot(other, 1), scene, 1);
    REQUIRE(worker.wait_current(60));
    auto r = worker.result(1);
    REQUIRE(r);
    REQUIRE(r->error.empty());
    REQUIRE(r->error_tile);
    const ErrorTileCheck expected = error_tile_check(*scene, other, start, TestIntegrand::Edge,
                                                     studio_error_tile_integrands(64));
    CHECK(r->error_tile->tile.error == expected.tile.error);
    CHECK(r->error_tile->white_noise.perceived == expected.white_noise.perceived);
    CHECK(r->error_tile->quality.spectrum == expected.quality.spectrum);
    // the panel's spectrum is the tile's error spectrum: radius T/2, frequencies in cycles per
    // pixel
    const PowerSpectrum spectrum = error_tile_spectrum(expected.quality);
    CHECK(r->width == 65);
    CHECK(r->rgba.size() == 65u * 65u * 4u);
    CHECK(r->radial.frequency.back() == Approx(radial_average(spectrum).frequency.back()));
    CHECK(r->radial.frequency.back() <= 0.75);  // the corner of the T/2 square: 0.5 sqrt(2)
    CHECK(r->low_frequency_power == expected.quality.low_frequency_power);
    CHECK(r->low_frequency_power == Approx(1.0).margin(0.3));  // white noise for a tile
    CHECK(r->points == 4096);
    CHECK(r->error_tile->integrands == 64);
    CHECK(studio_error_tile_integrands(128) == 16);  // the same work at four times the pixels
    CHECK(studio_error_tile_integrands(16) == 64);

    // the same points and integrand: nothing to redo, whatever the points' spectra's maximum
    // frequency (an error spectrum has every frequency to the tile's Nyquist); another
    // integrand: computed again
    worker.update({job}, snapshot(other, 1), scene, 1);
    REQUIRE(worker.wait_current(60));
    job.resolution = 3.0;
    worker.update({job}, snapshot(other, 1), scene, 1);
    REQUIRE(worker.wait_current(60));
    CHECK(worker.results_published() == 1);
    job.error_tile = TestIntegrand::Gaussian;
    worker.update({job}, snapshot(other, 1), scene, 1);
    REQUIRE(worker.wait_current(60));
    CHECK(worker.results_published() == 2);
    CHECK(worker.result(1)->error_tile->integrand == TestIntegrand::Gaussian);
    // the optimizer's own start: the tile is that white noise, both images alike
    worker.update({job}, snapshot(start, 2), scene, 1);
    REQUIRE(worker.wait_current(60));
    CHECK(worker.result(1)->error_tile->tile.error ==
          worker.result(1)->error_tile->white_noise.error);
    // points of another scene (an edit under way) are an error result, not a crash
    worker.update({job}, snapshot(white_noise(100, 2, 1), 3), scene, 1);
    REQUIRE(worker.wait_current(60));
    CHECK_FALSE(worker.result(1)->error.empty());
}

TEST_CASE("error images: blue below, white at zero, red above, both of a pair on one scale") {
    const std::vector<double> a = {-1.0, 0.0, 0.5, 2.0}, b = {0.25, -1.5};
    const double limit = shared_error_limit(a, b);
    CHECK(limit == 2.0);
    const std::vector<std::uint8_t> px = error_rgba(a, 1.0);
    REQUIRE(px.size() == 16);
    CHECK(px[2] > 2 * px[0]);                               // -limit: blue
    CHECK((px[4] == 255 && px[5] == 255 && px[6] == 255));  // 0: white
    CHECK(px[8] > px[10]);                                  // half way to red: reddish
    CHECK(px[8] < 255);
    CHECK(px[12] > 3 * px[14]);  // beyond the limit: the limit's red
    CHECK(std::vector<std::uint8_t>(px.begin() + 12, px.end()) == error_rgba({1.0}, 1.0));
    for (std::size_t i = 3; i < px.size(); i += 4) CHECK(px[i] == 255);
    CHECK(shared_error_limit({0.0}, {0.0}) > 0);  // a zero image draws white, not NaN
}

TEST_CASE("an error tile's spectra panel starts with its error images, other scenes with spectra") {
    ui::SpectraPanelState state;
    const Scene tile = make_preset("error-tile-128");
    ui::reset_sections(state, tile);
    REQUIRE(state.sections.size() == 1);
    CHECK(state.sections[0].error_tile);
    CHECK(ui::section_title_of(tile, state.sections[0]) == "Error images");
    CHECK(ui::section_slug_of(tile, state.sections[0]) == "error_images");
    ui::reset_sections(state, make_preset("two-class"));
    REQUIRE(state.sections.size() == 3);
    for (const auto& s : state.sections) CHECK_FALSE(s.error_tile);
}
