#include "app/render/scene_drawing.h"

namespace fsot {

SceneDrawing::SceneDrawing(const Scene& scene, const PlacementStyle& style)
    : scene_(scene), style_(style) {
    const std::optional<StippleSettings> settings = stipple_settings_of(scene);
    if (!settings) return;
    // the index ranges and the dot size come from the image, as the studio's paper view makes them
    stipple_ = make_stipple_scene(*settings);
    stipple_->scene = scene;
}

StippleDrawing SceneDrawing::draw(const PointSet& points) const {
    if (stipple_) return make_stipple_drawing(*stipple_, points, 1.0);
    return make_placement_drawing(scene_, points, style_.colour.value_or(PlacementColour::Class),
                                  style_.size.value_or(PlacementSize::Equal));
}

}  // namespace fsot
