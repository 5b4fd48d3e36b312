#pragma once
#include <string>
#include <vector>

#include "core/stipple_scene.h"
#include "ui/commands.h"
#include "ui/layout_probe.h"

namespace fsot::ui {

struct StipplePanelState {
    int gesture = 0;  // counts slider drags, one undo entry each
};

// What the panel shows of the current stippling scene (core/stipple_scene.h): the settings
// that make it and what the generator chose and said.
struct StipplePanelInfo {
    StippleSettings settings;
    std::vector<std::string> channel_names;  // the channels kept, in index-range order
    std::vector<ToneReport> tones;           // per channel kept
    std::vector<double> ink_share;           // per channel kept: its share of the points
    std::vector<std::string> notices;        // channels left out, ...
    std::string error;                       // why the image could not be read again
};

// The stippling section of the Classes panel, for scenes that are stipplings of an image:
// colours (mono, CMYK, RGB), levels (auto, none, or black and white points), gamma (a number,
// or chosen for the dots in mono). Every change regenerates the scene through the generator
// (a Restipple command), as `fsot stipple` would with those options.
void stipple_panel(StipplePanelState& state, const StipplePanelInfo& info, CommandQueue& commands,
                   LayoutProbe* probe);

}  // namespace fsot::ui
