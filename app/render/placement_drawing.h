#pragma once
// Object placements drawn as previews (paper Fig. 1 middle and Fig. 13): one round object per
// point on white, coloured by its class (the scene's finest class: placement's 7 colours) or by
// its class coordinate c (placement-continuous), optionally sized by c. The drawing is a
// StippleDrawing with opaque objects, so PNG, SVG and PDF come from the stipple writers.
#include <string>

#include "app/render/stipple_drawing.h"
#include "core/point_set.h"
#include "core/scene.h"

namespace fsot {

enum class PlacementColour { Class, Coordinate };
enum class PlacementSize { Equal, Coordinate };

PlacementColour placement_colour_from_string(const std::string& name);  // class, coordinate; throws
PlacementSize placement_size_from_string(const std::string& name);      // equal, coordinate; throws

// Objects of 0.8 hexagonal spacings of the n points (sized by c: 0.4 to 1.2 of it); the coordinate
// colours are kPlacementRampSteps steps of a dark-blue-to-yellow ramp. Index-coordinate scenes
// with at least two coordinates (an Error otherwise).
inline constexpr int kPlacementRampSteps = 32;
StippleDrawing make_placement_drawing(const Scene& scene, const PointSet& points,
                                      PlacementColour colour, PlacementSize size);

}  // namespace fsot
