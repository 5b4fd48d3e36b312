#pragma once
#include <string>
#include <vector>

namespace fsot::ui {

// Axis ranges and ticks of the studio's plots, free of ImGui so that tests check them.

struct AxisRange {
    double lo = 0, hi = 1;
};

// The range shown for data in [lo, hi] (axis units: log10 of the value on a log axis). A
// single value gets room around it without crossing zero when the data are non-negative
// (iteration 0 after a reset shows 0 to 1, not -0.5 to 0.5); `integer` axes (iterations)
// span at least 1.
AxisRange axis_range(double lo, double hi, bool log, bool integer, bool non_negative);

struct Tick {
    double at = 0;      // axis units
    std::string label;  // the value, with as many digits as the spacing needs
};

// About `target` ticks at 1, 2, 5 x 10^k over the range (whole numbers on integer axes), or
// at decades (1-2-5 or 1-3 within them when few) on log axes. Labels never repeat: they carry
// the digits that tell neighbours apart ("971.2 971.4", not "971 971").
std::vector<Tick> axis_ticks(const AxisRange& range, bool log, bool integer, int target);

}  // namespace fsot::ui
