#pragma once
// What a stippling looks like on paper: one round dot per point in its ink's colour, at the
// image's aspect ratio (placements, app/render/placement_drawing.h, draw objects the same way).
// Drawn by app/render/stipple_render.cpp (cairo: PNG, SVG, PDF); the dot size is computed here so
// that every output (and the studio's paper view) agrees.
#include <array>
#include <string>
#include <vector>

#include "core/point_set.h"
#include "core/stipple_scene.h"

namespace fsot {

struct StippleDrawing {
    double extent_x = 1, extent_y = 1;  // the image's rectangle in the domain, [0,ex] x [0,ey]
    Paper paper = Paper::White;
    std::vector<std::array<double, 3>> inks;  // colour per ink
    std::vector<int> ink_of_point;            // per point: index into inks (-1: not drawn)
    double dot_diameter = 0.01;               // in domain units (the unit square's side)
    // Per point: its diameter over dot_diameter (empty: every dot alike; placements size objects).
    std::vector<double> dot_scale;
    // Inks blend (multiply on white, screen on black); objects (placements) cover one another.
    bool blend = true;
    double diameter_of(std::size_t i) const {
        return dot_scale.empty() ? dot_diameter : dot_diameter * dot_scale[i];
    }
};

// The adaptive dot diameter: 0.8 of the hexagonal spacing sqrt(2 / (sqrt(3) rho)) of the points
// where they are densest (rho at the 99th percentile of the stippled density, over the union of
// all inks; the lightest inked pixel where fewer than 1% have ink), so that dots in the darkest
// tenth nearly touch and lighter tones keep their ratio.
// `density` holds the pixels' summed ink densities (unnormalised), `points` the point count.
double adaptive_dot_diameter(const std::vector<double>& density, int width, int height,
                             std::size_t points);

// A drawing of `points` for a generated stippling scene: each point in the ink of its channel's
// index range. `dot_scale` multiplies the adaptive diameter; `dot_mm` > 0 sets it instead, in
// millimetres on a page whose long side is `page_mm`.
StippleDrawing make_stipple_drawing(const StippleScene& stipple, const PointSet& points,
                                    double dot_scale, double dot_mm = 0, double page_mm = 180);

// True when the build can draw PNG and PDF (cairo was found); SVG is always written.
bool can_render_stipples();
// SVG without cairo (cairo's SVG turns blended groups into embedded bitmaps): circles in one
// group per ink, blended with CSS mix-blend-mode (multiply for inks, screen for lights).
void write_stipple_svg(const std::string& path, const StippleDrawing& drawing,
                       const PointSet& points, double page_mm = 180);
// Whether `path` names a rendered format (.png, .svg, .pdf).
bool is_render_path(const std::string& path);
// Draws to .png (`png_pixels` per unit side), .pdf (unit side `page_mm`) or .svg, atomically;
// throws an Error (naming the missing cairo, or the file) when it cannot.
void render_stipples(const std::string& path, const StippleDrawing& drawing, const PointSet& points,
                     int png_pixels = 2400, double page_mm = 180);

}  // namespace fsot
