#include "app/studio/stipple_state.h"

#include <numeric>
#include <utility>

#include "core/error.h"

namespace fsot::studio {

void StippleState::follow(const Scene& scene, std::uint64_t revision) {
    if (revision == revision_) return;
    revision_ = revision;
    std::optional<StippleSettings> settings = stipple_settings_of(scene);
    if (!settings) {
        if (stipple_ || settings_) set(std::nullopt, std::nullopt);
        error_.clear();
        return;
    }
    try {
        StippleScene made = make_stipple_scene(*settings);
        made.scene = scene;  // the document's own (its name, optimizer settings, any edits)
        error_.clear();
        set(std::move(made), settings);
    } catch (const Error& e) {
        // The scene names an image that cannot be read now: the panel says so, the scene
        // stays as it is (the optimizer reports the same problem).
        error_ = e.what();
        new_error_ = "stippling: " + error_;
        set(std::nullopt, settings);
    }
}

void StippleState::adopt(StippleScene stipple, const StippleSettings& settings,
                         std::uint64_t revision) {
    revision_ = revision;
    error_.clear();
    set(std::move(stipple), settings);
}

void StippleState::set(std::optional<StippleScene> stipple,
                       std::optional<StippleSettings> settings) {
    stipple_ = std::move(stipple);
    settings_ = std::move(settings);
    if (stipple_)
        drawing_ = make_stipple_drawing(*stipple_, PointSet(stipple_->scene.points.count, 2), 1.0);
    ++version_;
}

PointSet StippleState::start_points() const {
    if (!stipple_) throw Error("the scene is not a stippling");
    return initial_stipple_points(*stipple_);
}

ui::StipplePanelInfo StippleState::panel_info() const {
    ui::StipplePanelInfo info;
    if (settings_) info.settings = *settings_;
    info.error = error_;
    if (!stipple_) return info;
    const double total = std::accumulate(stipple_->ink.begin(), stipple_->ink.end(), 0.0);
    for (std::size_t k = 0; k < stipple_->colours.channels.size(); ++k) {
        info.channel_names.push_back(stipple_->colours.channels[k].name);
        info.tones.push_back(stipple_->tones[k].report);
        info.ink_share.push_back(total > 0 ? stipple_->ink[k] / total : 0);
    }
    info.notices = stipple_->notices;
    return info;
}

}  // namespace fsot::studio
