#include "ui/view_mapping.h"

#include <algorithm>

namespace fsot::ui {
namespace {
constexpr double kMargin = 0.94;  // the fitted square fills 94% of the shorter side
constexpr double kMinZoom = 0.2, kMaxZoom = 400.0;
}  // namespace

ViewMapping map_view(const PointViewCamera& camera, double width, double height, bool tiled) {
    ViewMapping m;
    m.width = std::max(width, 1.0);
    m.height = std::max(height, 1.0);
    double fit = std::min(m.width, m.height) * kMargin / (tiled ? 3.0 : 1.0);
    m.scale = fit * camera.zoom;
    m.origin_x = m.width / 2 - camera.center_x * m.scale;
    m.origin_y = m.height / 2 + camera.center_y * m.scale;
    return m;
}

void zoom_about(PointViewCamera& camera, double px, double py, double factor, double width,
                double height, bool tiled) {
    ViewMapping before = map_view(camera, width, height, tiled);
    double x = before.to_domain_x(px), y = before.to_domain_y(py);
    camera.zoom = std::clamp(camera.zoom * factor, kMinZoom, kMaxZoom);
    double scale = map_view(camera, width, height, tiled).scale;
    camera.center_x = x + (before.width / 2 - px) / scale;
    camera.center_y = y + (py - before.height / 2) / scale;
}

void pan_by(PointViewCamera& camera, double dx, double dy, double width, double height,
            bool tiled) {
    double scale = map_view(camera, width, height, tiled).scale;
    camera.center_x -= dx / scale;
    camera.center_y += dy / scale;
}

}  // namespace fsot::ui
