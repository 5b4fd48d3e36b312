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
