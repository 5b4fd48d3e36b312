#include "ui/plot_ticks.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace fsot::ui {
namespace {

double nice_step(double span, int target, bool integer) {
    const double raw = span / std::max(1, target);
    const double mag = std::pow(10.0, std::floor(std::log10(raw)));
    const double r = raw / mag;
    double step = mag * (r < 1.5 ? 1 : r < 3.5 ? 2 : r < 7.5 ? 5 : 10);
    if (integer) step = std::max(1.0, std::round(step));
    return step;
}

// A linear tick's label: fixed digits enough for `step`, or powers of ten for very large or
// very small values.
std::string linear_label(double v, double step, double magnitude) {
    char buf[32];
    if (v == 0) return "0";
    if (step >= 1 && magnitude < 1e7) {  // whole numbers: iterations, seconds
        std::snprintf(buf, sizeof buf, "%.0f", v);
        return buf;
    }
    if (magnitude >= 1e5 || magnitude < 1e-2) {
        // Significant digits to tell ticks `step` apart at this magnitude.
        const int digits = std::clamp(int(std::ceil(std::log10(magnitude / step) + 1e-9)), 1, 6);
        std::snprintf(buf, sizeof buf, "%.*e", digits - 1, v);
        return buf;
    }
    const int decimals = std::clamp(int(-std::floor(std::log10(step) + 1e-9)), 0, 6);
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
    return buf;
}

std::string log_label(double exponent) {
    char buf[32];
    const double v = std::pow(10.0, exponent);
    if (v >= 1e-2 && v < 1e5)
        std::snprintf(buf, sizeof buf, "%g", std::round(v * 1e6) / 1e6);
    else
        std::snprintf(buf, sizeof buf, "%.0e", v);
    return buf;
}

}  // namespace

AxisRange axis_range(double lo, double hi, bool log, bool integer, bool non_negative) {
    AxisRange r{lo, hi};
    if (hi - lo > 1e-12 * std::max(1.0, std::abs(hi))) {
        if (integer && hi - lo < 1) r.hi = lo + 1;
        return r;
    }
    if (log) return {lo - 0.5, hi + 0.5};  // half a decade either side
    double half = lo != 0 ? std::abs(lo) * 0.1 : 0.5;
    if (integer) half = std::max(half, 0.5);
    r = {lo - half, hi + half};
    if (non_negative && r.lo < 0) r = {0, std::max(hi + half, 2 * half)};
    return r;
}

std::vector<Tick> axis_ticks(const AxisRange& r, bool log, bool integer, int target) {
    std::vector<Tick> ticks;
    const double span = r.hi - r.lo;
    if (!(span > 0)) return ticks;
    if (log) {
        if (span >= 2.0) {
            const double every = std::max(1.0, std::floor(span / std::max(1, target)));
            for (double d = std::ceil(r.lo); d <= r.hi + 1e-9; d += every)
                ticks.push_back({d, log_label(d)});
            return ticks;
        }
        // Up to two decades: 1-2-5 steps, or 1-3, or decades, whichever fits.
        const std::vector<std::vector<double>> steps = {{1, 2, 5}, {1, 3}, {1}};
        for (const auto& mantissas : steps) {
            ticks.clear();
            for (double decade = std::floor(r.lo); decade <= r.hi; decade += 1)
                for (double m : mantissas) {
                    const double v = decade + std::log10(m);
                    if (v >= r.lo - 1e-9 && v <= r.hi + 1e-9) ticks.push_back({v, log_label(v)});
                }
            if (int(ticks.size()) <= target + 1 && ticks.size() >= 2) break;
        }
        return ticks;
    }
    const double step = nice_step(span, target, integer);
    const double magnitude = std::max(std::abs(r.lo), std::abs(r.hi));
    for (double t = std::ceil(r.lo / step - 1e-9) * step; t <= r.hi + step * 1e-9; t += step) {
        const double v = std::abs(t) < step * 1e-9 ? 0.0 : t;
        ticks.push_back({v, linear_label(v, step, magnitude)});
    }
    return ticks;
}

}  // namespace fsot::ui
