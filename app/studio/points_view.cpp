#include "app/studio/points_view.h"

#include "ui/class_palette.h"
#include "ui/point_style.h"

namespace fsot::studio {

void PointsView::sync(const PointSnapshot* snapshot, const Scene& scene, std::uint64_t revision,
                      const ui::PointFilter& filter) {
    if (snapshot && snapshot->sequence != drawn_sequence_) {
        buffer_.upload_positions(snapshot->points);
        drawn_sequence_ = snapshot->sequence;
    }
    const std::size_t n = buffer_.count();
    if (revision == colored_revision_ && n == colored_count_ && filter == colored_filter_) return;
    std::vector<std::uint32_t> colors;
    if (n == scene.points.count) {
        if (revision != colored_revision_ || strongest_.size() != n) strongest_ = ui::strongest_classes(scene);
        colors = ui::point_colors(scene, strongest_, filter);
    } else {
        // The optimizer has not caught up with a new point count yet: neutral until it has.
        colors.assign(n, ui::pack_rgba8({0.55f, 0.56f, 0.60f}));
    }
    shown_ = 0;
    for (std::uint32_t c : colors) shown_ += (c >> 24) != 0;
    buffer_.upload_colors(colors);
    colored_revision_ = revision;
    colored_count_ = n;
    colored_filter_ = filter;
}

void PointsView::render(const ui::PointsViewState& state, const ui::TextureImage* underlay) {
    target_.resize(state.view_width, state.view_height);
    ui::ViewMapping mapping = ui::map_view(state.camera, target_.width(), target_.height(), state.tiled);
    ui::PointDrawStyle style;
    style.radius_px = ui::point_radius_px(state, mapping, buffer_.count());
    style.tiled = state.tiled;
    style.underlay = state.underlay ? underlay : nullptr;
    renderer_.draw(target_, mapping, buffer_, style);
}

}  // namespace fsot::studio
