#pragma once
#include <imgui.h>

#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "app/render/stipple_drawing.h"
#include "app/studio/point_snapshot.h"
#include "core/scene.h"
#include "ui/point_buffer.h"
#include "ui/point_renderer.h"
#include "ui/points_panel.h"
#include "ui/render_cache.h"

namespace fsot {
class DevicePositions;
class GlBufferInterop;  // gpu/gl_interop.h
}  // namespace fsot

namespace fsot::studio {

// The GL side of the points view: keeps the point buffer in step with the latest snapshot
// (positions) and with the scene and filter (colours), and draws the points where the panel
// put its view, from within ImGui's rendering (a draw-list callback): no offscreen copy.
// Snapshots that carry a device copy of the points (CUDA backend) are written into the
// position buffer on the GPU through CUDA-OpenGL interop; where that cannot work (the GL
// context is not on the CUDA device) the view says so once and uploads from the host.
class PointsView {
  public:
    PointsView();
    ~PointsView();
    // Uploads what changed since the last call; cheap when nothing did.
    // `paper` (a stippling's drawing, `paper_version` changing with it) when the paper view
    // is on: the points in their inks, the dot size of the drawing.
    void sync(const PointSnapshot* snapshot, const Scene& scene, std::uint64_t scene_revision,
              const ui::PointFilter& filter, const StippleDrawing* paper = nullptr,
              std::uint64_t paper_version = 0);
    // What the next draw callback draws: the panel's view state (read at draw time) and
    // the underlay. `state` must outlive the frame's rendering.
    // `underlay_version` changes whenever the underlay's content does.
    void prepare(const ui::PointsViewState* state, const ui::TextureImage* underlay,
                 std::uint64_t underlay_version);
    // How many times the points were drawn (not copied from the cache), for tests.
    std::uint64_t redraws() const { return redraws_; }
    // For ui::PointsViewInfo: ImGui calls it with `this` as the callback data.
    static void draw_callback(const ImDrawList* list, const ImDrawCmd* command);

    std::size_t shown() const { return shown_; }
    std::size_t total() const { return buffer_.count(); }
    // Whether the positions on screen came through CUDA-OpenGL interop (else the host).
    bool drawn_from_device() const { return drawn_from_device_; }
    // What the view has to say about the interop path (once each): a notice and an error.
    std::string take_notice() { return std::exchange(notice_, {}); }
    std::string take_error() { return std::exchange(error_, {}); }

  private:
    void draw(const ImDrawCmd& command);
    bool write_device_positions(const DevicePositions& positions);

    // What the cached drawing shows: it is drawn again when any of this changes.
    struct CacheKey {
        std::uint64_t sequence = 0, colors = 0;
        int width = 0, height = 0;
        double zoom = 0, center_x = 0, center_y = 0;
        bool tiled = false, paper = false;
        float radius = 0;
        const ui::TextureImage* underlay = nullptr;
        std::uint64_t underlay_version = 0;
        bool operator==(const CacheKey& o) const {
            return sequence == o.sequence && colors == o.colors && width == o.width &&
                   height == o.height && zoom == o.zoom && center_x == o.center_x &&
                   center_y == o.center_y && tiled == o.tiled && paper == o.paper &&
                   radius == o.radius && underlay == o.underlay &&
                   underlay_version == o.underlay_version;
        }
    };

    ui::PointRenderer renderer_;
    ui::PointBuffer buffer_;
    ui::RenderCache cache_;
    CacheKey cached_;
    std::uint64_t colors_version_ = 0, underlay_version_ = 0, redraws_ = 0;
    const ui::PointsViewState* state_ = nullptr;
    const ui::TextureImage* underlay_ = nullptr;
    std::uint64_t drawn_sequence_ = 0, colored_revision_ = 0;
    std::size_t colored_count_ = 0;
    ui::PointFilter colored_filter_;
    const StippleDrawing* paper_ = nullptr;  // what the colours and the dot size follow
    std::uint64_t colored_paper_version_ = 0;
    std::vector<int> strongest_;
    std::size_t shown_ = 0;

    // Destroyed before buffer_ (declared after it): unregistered while the buffer exists.
    std::unique_ptr<GlBufferInterop> interop_;
    std::uint64_t interop_storage_ = 0;
    std::uint64_t device_writes_ = 0;
    bool interop_failed_ = false;
    bool drawn_from_device_ = false;
    std::string notice_, error_;
};

}  // namespace fsot::studio
