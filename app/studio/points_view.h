#pragma once
#include <cstdint>
#include <vector>

#include <imgui.h>

#include "app/studio/point_snapshot.h"
#include "core/scene.h"
#include "ui/point_buffer.h"
#include "ui/point_renderer.h"
#include "ui/points_panel.h"
#include "ui/render_target.h"

namespace fsot::studio {

// The GL side of the points view: keeps the point buffer in step with the latest snapshot
// (positions) and with the scene and filter (colours), and renders the view offscreen at
// the size the panel asked for.
class PointsView {
public:
    PointsView() = default;
    // Uploads what changed since the last call; cheap when nothing did.
    void sync(const PointSnapshot* snapshot, const Scene& scene, std::uint64_t scene_revision,
              const ui::PointFilter& filter);
    void render(const ui::PointsViewState& state, const ui::TextureImage* underlay);

    ImTextureID texture() const {
        return reinterpret_cast<ImTextureID>(static_cast<std::uintptr_t>(target_.texture()));
    }
    std::size_t shown() const { return shown_; }
    std::size_t total() const { return buffer_.count(); }

private:
    ui::PointRenderer renderer_;
    ui::PointBuffer buffer_;
    ui::RenderTarget target_;
    std::uint64_t drawn_sequence_ = 0, colored_revision_ = 0;
    std::size_t colored_count_ = 0;
    ui::PointFilter colored_filter_;
    std::vector<int> strongest_;
    std::size_t shown_ = 0;
};

}  // namespace fsot::studio
