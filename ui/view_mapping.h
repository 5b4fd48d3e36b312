#pragma once

namespace fsot::ui {

// What the user chose to look at in the points view: a zoom factor (1 fits the unit square,
// or the 3x3 tiling, with a margin) and the domain point at the centre of the view.
struct PointViewCamera {
    double zoom = 1.0;
    double center_x = 0.5, center_y = 0.5;
};

// The camera resolved for a view of `width` x `height` pixels: domain (x, y), y upwards, to
// pixel (px, py), py downwards.
struct ViewMapping {
    double scale = 1;                   // pixels per domain unit
    double origin_x = 0, origin_y = 0;  // pixel of domain point (0, 0)
    double width = 1, height = 1;

    double to_pixel_x(double x) const { return origin_x + x * scale; }
    double to_pixel_y(double y) const { return origin_y - y * scale; }
    double to_domain_x(double px) const { return (px - origin_x) / scale; }
    double to_domain_y(double py) const { return (origin_y - py) / scale; }
};

ViewMapping map_view(const PointViewCamera& camera, double width, double height, bool tiled);

// Zoom by `factor` keeping the domain point under pixel (px, py) where it is.
void zoom_about(PointViewCamera& camera, double px, double py, double factor, double width,
                double height, bool tiled);
// Move the view with the mouse: the content follows a drag of (dx, dy) pixels.
void pan_by(PointViewCamera& camera, double dx, double dy, double width, double height, bool tiled);

}  // namespace fsot::ui
