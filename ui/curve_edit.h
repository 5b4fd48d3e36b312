#pragma once
#include <vector>

#include "core/class_function.h"

namespace fsot::ui {

// The edits the curve widget makes to a class function, free of ImGui so that tests call
// them directly. Every result keeps control points sorted with distinct c in [0, 1] and w in
// [0, 1]; whether the maximum is exactly 1 (paper eq. 5) is left to the scene's validation,
// which the app runs on every edit.

inline constexpr double kMinControlGap = 1e-3;  // smallest distance in c between two points

bool is_curve(ClassFunctionKind kind);  // staircase, linear or smooth

// A draggable handle: a control point, or for a box one of its two edges (drawn at w = 0.5).
struct CurveHandle {
    double c = 0, w = 0;
    bool moves_w = true;  // box edges move along c only
};
std::vector<CurveHandle> curve_handles(const ClassFunction& f);

// Moves handle `index` towards (c, w), clamped between its neighbours.
void move_handle(ClassFunction& f, int index, double c, double w);
// Adds a control point; returns its index, or -1 when too close to an existing one.
int insert_control_point(ClassFunction& f, double c, double w);
// Removes a control point; a curve keeps at least one. Returns whether it removed one.
bool remove_control_point(ClassFunction& f, int index);
// Switches between box, staircase, linear and smooth, keeping the shape where it can.
void convert_function(ClassFunction& f, ClassFunctionKind kind);
// Scales the values so that the maximum is 1; no change when all values are 0.
void normalise_function(ClassFunction& f);

enum class CurvePreset {
    Constant,           // box over [0, 1): every point in one subclass
    RampUp,             // linear 0 -> 1: every suffix is a subclass
    RampDown,           // linear 1 -> 0: every prefix is a subclass (progressive)
    StaircaseEqual,     // k decreasing steps of equal length: k nested prefixes
    StaircasePowerOf2,  // k decreasing steps at c = 2^-j: prefixes doubling in size
};
const char* to_string(CurvePreset preset);
// `steps` is used by the staircases (at least 1).
ClassFunction make_curve_preset(CurvePreset preset, int steps);

}  // namespace fsot::ui
