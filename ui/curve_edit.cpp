#include "ui/curve_edit.h"

#include <algorithm>
#include <cmath>

namespace fsot::ui {

bool is_curve(ClassFunctionKind kind) {
    return kind == ClassFunctionKind::Staircase || kind == ClassFunctionKind::Linear ||
           kind == ClassFunctionKind::Smooth;
}

std::vector<CurveHandle> curve_handles(const ClassFunction& f) {
    std::vector<CurveHandle> handles;
    if (f.kind == ClassFunctionKind::Box) {
        handles.push_back({f.lo, 0.5, false});
        handles.push_back({f.hi, 0.5, false});
    } else if (is_curve(f.kind)) {
        for (const auto& p : f.points) handles.push_back({p.c, p.w, true});
    }
    return handles;
}

void move_handle(ClassFunction& f, int index, double c, double w) {
    if (f.kind == ClassFunctionKind::Box) {
        if (index == 0)
            f.lo = std::clamp(c, 0.0, f.hi - kMinControlGap);
        else if (index == 1)
            f.hi = std::clamp(c, f.lo + kMinControlGap, 1.0);
        return;
    }
    if (!is_curve(f.kind) || index < 0 || index >= int(f.points.size())) return;
    double lo = index > 0 ? f.points[index - 1].c + kMinControlGap : 0.0;
    double hi = index + 1 < int(f.points.size()) ? f.points[index + 1].c - kMinControlGap : 1.0;
    f.points[index].c = std::clamp(c, lo, std::max(lo, hi));
    f.points[index].w = std::clamp(w, 0.0, 1.0);
}

int insert_control_point(ClassFunction& f, double c, double w) {
    if (!is_curve(f.kind)) return -1;
    c = std::clamp(c, 0.0, 1.0);
    for (const auto& p : f.points)
        if (std::abs(p.c - c) < kMinControlGap) return -1;
    auto it = std::lower_bound(f.points.begin(), f.points.end(), c,
                               [](const ControlPoint& p, double v) { return p.c < v; });
    it = f.points.insert(it, ControlPoint{c, std::clamp(w, 0.0, 1.0)});
    return int(it - f.points.begin());
}

bool remove_control_point(ClassFunction& f, int index) {
    if (!is_curve(f.kind) || f.points.size() <= 1 || index < 0 || index >= int(f.points.size()))
        return false;
    f.points.erase(f.points.begin() + index);
    return true;
}

void convert_function(ClassFunction& f, ClassFunctionKind kind) {
    if (kind == f.kind) return;
    if (kind == ClassFunctionKind::Box) {
        // The box covering where the function is at its maximum.
        double lo = 0, hi = 1;
        if (is_curve(f.kind) && !f.points.empty()) {
            double wmax = 0;
            for (const auto& p : f.points) wmax = std::max(wmax, p.w);
            auto first = std::find_if(f.points.begin(), f.points.end(),
                                      [&](auto& p) { return p.w == wmax; });
            lo = first->c;
            auto next = std::find_if(first, f.points.end(), [&](auto& p) { return p.w < wmax; });
            hi = next == f.points.end() ? 1.0 : next->c;
        }
        f = ClassFunction::box(lo, std::max(hi, lo + kMinControlGap));
        return;
    }
    if (f.kind == ClassFunctionKind::Box) {
        std::vector<ControlPoint> p;
        if (f.lo > 0) p.push_back({0.0, 0.0});
        p.push_back({f.lo, 1.0});
        if (f.hi < 1) p.push_back({f.hi, 0.0});
        f.points = p;
    } else if (!is_curve(f.kind)) {
        f.points = {{0.0, 1.0}};
    }
    f.kind = kind;
}

void normalise_function(ClassFunction& f) {
    if (!is_curve(f.kind)) return;
    double wmax = 0;
    for (const auto& p : f.points) wmax = std::max(wmax, p.w);
    if (wmax <= 0) return;
    for (auto& p : f.points) p.w = std::min(1.0, p.w / wmax);
    // Division can land a hair below 1; the largest value must be exactly 1.
    for (auto& p : f.points)
        if (p.w > 1.0 - 1e-12) p.w = 1.0;
}

const char* to_string(CurvePreset preset) {
    switch (preset) {
    case CurvePreset::Constant: return "Constant (box)";
    case CurvePreset::RampUp: return "Ramp up";
    case CurvePreset::RampDown: return "Ramp down (progressive)";
    case CurvePreset::StaircaseEqual: return "Staircase, equal steps";
    case CurvePreset::StaircasePowerOf2: return "Staircase, powers of 2";
    }
    return "?";
}

ClassFunction make_curve_preset(CurvePreset preset, int steps) {
    steps = std::max(1, steps);
    switch (preset) {
    case CurvePreset::Constant: return ClassFunction::box(0, 1);
    case CurvePreset::RampUp: return ClassFunction::linear({{0, 0}, {1, 1}});
    case CurvePreset::RampDown: return ClassFunction::linear({{0, 1}, {1, 0}});
    case CurvePreset::StaircaseEqual: {
        std::vector<ControlPoint> p;
        for (int j = 0; j < steps; ++j) p.push_back({double(j) / steps, double(steps - j) / steps});
        return ClassFunction::staircase(p);
    }
    case CurvePreset::StaircasePowerOf2: {
        // Step j >= 1 starts at c = 2^(j - steps), step 0 at 0: the subclass just below step
        // j's value is the first 2^(j + 1 - steps) of the points.
        std::vector<ControlPoint> p;
        for (int j = 0; j < steps; ++j) {
            double c = j == 0 ? 0.0 : std::ldexp(1.0, j - steps);
            p.push_back({c, double(steps - j) / steps});
        }
        return ClassFunction::staircase(p);
    }
    }
    return ClassFunction::box(0, 1);
}

}  // namespace fsot::ui
