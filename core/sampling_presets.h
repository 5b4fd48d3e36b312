#pragma once
// The paper's section 7 applications on index coordinates, as built-in presets (docs/algorithm.md
// "Application presets" has their measurements):
//   progressive        every prefix of the point order is a subclass: a linear ramp (Fig. 15's
//                      fully progressive extreme)
//   progressive-steps  a staircase whose levels are equal in log2 scale (Fig. 15's variants)
//   ramp-split         two linear ramps, left and right: split anywhere (Fig. 11)
//   placement          7 colours of objects and their union (Fig. 1 middle)
//   placement-continuous  ramp-split's classes, whose class coordinate is the objects' continuous
//                      attribute (colour or size, Fig. 13)
#include <cstddef>
#include <string>

#include "core/scene.h"

namespace fsot {

// The chance that a direction is a coordinate axis in the presets of bounded, uniform scenes
// (blue-noise, two-class, three-class, placement): an axis is the one projection in which a face
// is a point, so it is the one that sees rows along that face (their distances to it on a comb)
// and spreads them, where the other directions see rows a few spacings long at most. Without it
// the union of two-class read 35 to 56 on face_rows (irregular sets 1 to 4), with it 1 to 8;
// 0.005 left 3 to 16, 0.05 cost a third of the low-frequency power (docs/algorithm.md "The
// bounded rule and the lattice").
inline constexpr double kFaceAxisProbability = 0.01;

// A class of weight 1 with a uniform target: what every index-coordinate preset is made of.
ClassSpec uniform_class(std::string name, ClassFunction f);

Scene progressive_preset();
Scene progressive_steps_preset();
Scene ramp_split_preset();
Scene placement_preset();
Scene placement_continuous_preset();

// A staircase of `levels` prefixes equal in log2 scale ending at all n points (n / 2^(levels-1),
// ..., n / 2, n), each prefix's subclass drawn with probability proportional to m^power (m its
// size): power 0 draws every level alike.
ClassFunction log2_staircase(int levels, double power);

}  // namespace fsot
