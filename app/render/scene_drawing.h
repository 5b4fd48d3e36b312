#pragma once
// What `fsot run -o .png/.svg/.pdf` draws. A stippling scene (core's stipple_settings_of: the
// rule by which the studio shows its Stippling panel and paper view) is drawn as `fsot stipple`
// draws it, one dot per point in its ink at the adaptive size; any other scene as a placement
// (app/render/placement_drawing.h).
#include <optional>

#include "app/render/placement_drawing.h"
#include "app/render/stipple_drawing.h"
#include "core/point_set.h"
#include "core/scene.h"
#include "core/stipple_scene.h"

namespace fsot {

// The placement options; unset: by class, of equal size.
struct PlacementStyle {
    std::optional<PlacementColour> colour;
    std::optional<PlacementSize> size;
};

class SceneDrawing {
  public:
    // Reads a stippling's image now, so that an unreadable one fails before the run. The style
    // applies to placements only (a stippling's dots take their inks' colours and one size).
    SceneDrawing(const Scene& scene, const PlacementStyle& style);
    bool is_stippling() const { return stipple_.has_value(); }
    StippleDrawing draw(const PointSet& points) const;

  private:
    const Scene& scene_;
    PlacementStyle style_;
    std::optional<StippleScene> stipple_;
};

}  // namespace fsot
