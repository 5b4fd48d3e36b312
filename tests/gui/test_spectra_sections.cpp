// The spectra a scene opens with: a progressive set shows its nested subclasses, not only the
// union, so that what the preset is for is on screen from the first frame.
#include <string>
#include <vector>

#include "core/analysis/subset.h"
#include "core/presets.h"
#include "tests/catch.h"
#include "ui/spectra_panel.h"

using namespace fsot;

namespace {
std::vector<std::size_t> section_sizes(const Scene& scene, const ui::SpectraPanelState& state) {
    std::vector<std::size_t> sizes;
    for (const auto& s : state.sections) sizes.push_back(select_subset(scene, s.subset).size());
    return sizes;
}
}  // namespace

TEST_CASE("a progressive set opens with spectra of its nested subclasses, smallest first",
          "[spectra_sections]") {
    ui::SpectraPanelState state;
    const Scene steps = make_preset("progressive-steps");
    ui::reset_sections(state, steps);
    // levels 256, 512, 1024, 2048 under the whole 4096: the smallest, the middle, the largest
    CHECK(section_sizes(steps, state) == std::vector<std::size_t>{4096, 256, 1024, 2048});
    CHECK(state.sections[1].follow_densest);
    CHECK_FALSE(state.sections[2].follow_densest);

    const Scene ramp = make_preset("progressive");
    ui::reset_sections(state, ramp);
    const auto sizes = section_sizes(ramp, state);
    REQUIRE(sizes.size() == 4);
    CHECK(sizes[0] == ramp.points.count);
    CHECK(sizes[1] < sizes[2]);
    CHECK(sizes[2] < sizes[3]);
    CHECK(sizes[3] < ramp.points.count);
    for (std::size_t k = 1; k < state.sections.size(); ++k)
        CHECK(ui::section_title_of(ramp, state.sections[k]).find("w > ") != std::string::npos);
}

TEST_CASE("a single class without subclasses opens with the union's spectrum alone",
          "[spectra_sections]") {
    ui::SpectraPanelState state;
    ui::reset_sections(state, make_preset("blue-noise"));
    CHECK(state.sections.size() == 1);
}
