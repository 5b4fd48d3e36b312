#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <utility>

#include "app/render/stipple_drawing.h"
#include "core/point_set.h"
#include "core/stipple_scene.h"
#include "ui/stipple_panel.h"

namespace fsot::studio {

// The stippling that the document's scene is, when it is one (core's stipple_settings_of):
// what the stippling panel shows, what the paper view draws (inks, dot size, the image's
// rectangle) and where a run starts (draws from the density, as `fsot stipple` starts).
// Follows the document: made again from the scene's own settings whenever it changed, so
// that undo, redo, a saved stippling scene read back and the presets all have it.
class StippleState {
  public:
    // Call when the document may have changed; cheap when `revision` is the one it follows.
    void follow(const Scene& scene, std::uint64_t revision);
    // The generator's result for `revision` (a Restipple just made it): no second reading.
    void adopt(StippleScene stipple, const StippleSettings& settings, std::uint64_t revision);

    bool active() const { return stipple_.has_value(); }
    // The scene is a stippling (its settings are known), even when its image cannot be read.
    bool is_stippling() const { return settings_.has_value(); }
    const StippleScene* stipple() const { return stipple_ ? &*stipple_ : nullptr; }
    const StippleDrawing* drawing() const { return stipple_ ? &drawing_ : nullptr; }
    // Changes whenever what stipple() and drawing() hold does.
    std::uint64_t version() const { return version_; }
    // The scene's start: each channel's points drawn from its density (core/stipple_scene.h).
    PointSet start_points() const;
    ui::StipplePanelInfo panel_info() const;
    // Why the scene's image could not be read again (once, for the notice log).
    std::string take_error() { return std::exchange(new_error_, {}); }

  private:
    void set(std::optional<StippleScene> stipple, std::optional<StippleSettings> settings);

    std::uint64_t revision_ = 0;
    std::optional<StippleScene> stipple_;
    std::optional<StippleSettings> settings_;
    StippleDrawing drawing_;
    std::uint64_t version_ = 0;
    std::string error_, new_error_;
};

}  // namespace fsot::studio
