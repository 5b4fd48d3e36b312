#include "app/studio/points_view.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "ui/class_palette.h"
#include "ui/point_style.h"
#if FSOT_HAVE_CUDA_GL
#include "gpu/device_positions.h"
#include "gpu/gl_interop.h"
#else
namespace fsot {
class GlBufferInterop {};  // never made without CUDA; complete so that interop_ can be destroyed
}  // namespace fsot
#endif

namespace fsot::studio {

PointsView::PointsView() = default;
PointsView::~PointsView() = default;

#if FSOT_HAVE_CUDA_GL
bool PointsView::write_device_positions(const DevicePositions& positions) {
    if (interop_failed_) return false;
    try {
        if (!interop_) {
            std::string why;
            if (!gl_context_on_cuda_device(&why)) throw Error(why);
        }
        buffer_.resize(positions.size());
        if (!interop_ || interop_storage_ != buffer_.position_storage()) {
            interop_.reset();
            interop_ =
                std::make_unique<GlBufferInterop>(buffer_.position_buffer(), positions.bytes());
            interop_storage_ = buffer_.position_storage();
        }
        interop_->write(positions.data(), positions.bytes());
    } catch (const Error& e) {
        interop_.reset();
        interop_failed_ = true;
        error_ = std::string("points are drawn through the host: ") + e.what();
        return false;
    }
    if (device_writes_++ == 0)
        notice_ = "points are drawn from the CUDA device buffer (CUDA-OpenGL interop)";
    return true;
}
#else
bool PointsView::write_device_positions(const DevicePositions&) { return false; }
#endif

void PointsView::sync(const PointSnapshot* snapshot, const Scene& scene, std::uint64_t revision,
                      const ui::PointFilter& filter, const StippleDrawing* paper,
                      std::uint64_t paper_version) {
    if (snapshot && snapshot->sequence != drawn_sequence_) {
        drawn_from_device_ =
            snapshot->device_positions && write_device_positions(*snapshot->device_positions);
        // A snapshot without host points always has a device copy (HostCopyPolicy); when that
        // copy cannot be drawn the previous points stay up until the next host snapshot.
        if (!drawn_from_device_ && snapshot->has_host_points)
            buffer_.upload_positions(snapshot->points);
        drawn_sequence_ = snapshot->sequence;
    }
    const std::size_t n = buffer_.count();
    if (paper && paper->ink_of_point.size() != n) paper = nullptr;  // not caught up yet
    const std::uint64_t paper_key = paper ? paper_version : 0;
    if (revision == colored_revision_ && n == colored_count_ && filter == colored_filter_ &&
        (paper != nullptr) == (paper_ != nullptr) && paper_key == colored_paper_version_)
        return;
    paper_ = paper;
    colored_paper_version_ = paper_key;
    std::vector<std::uint32_t> colors;
    if (n == scene.points.count) {
        if (revision != colored_revision_ || strongest_.size() != n)
            strongest_ = ui::strongest_classes(scene);
        colors = ui::point_colors(scene, strongest_, filter);
        if (paper)  // each dot in its ink, as the drawing has it; hidden ones stay hidden
            for (std::size_t i = 0; i < n; ++i) {
                const int ink = paper->ink_of_point[i];
                if (ink < 0 || (colors[i] >> 24) == 0) {
                    colors[i] = 0;
                    continue;
                }
                const auto& c = paper->inks[std::size_t(ink)];
                colors[i] = ui::pack_rgba8({float(c[0]), float(c[1]), float(c[2])});
            }
    } else {
        // The optimizer has not caught up with a new point count yet: neutral until it has.
        colors.assign(n, ui::pack_rgba8({0.55f, 0.56f, 0.60f}));
    }
    shown_ = 0;
    for (std::uint32_t c : colors) shown_ += (c >> 24) != 0;
    buffer_.upload_colors(colors);
    ++colors_version_;
    colored_revision_ = revision;
    colored_count_ = n;
    colored_filter_ = filter;
}

void PointsView::prepare(const ui::PointsViewState* state, const ui::TextureImage* underlay,
                         std::uint64_t underlay_version) {
    state_ = state;
    underlay_ = underlay;
    underlay_version_ = underlay_version;
}

void PointsView::draw_callback(const ImDrawList*, const ImDrawCmd* command) {
    static_cast<PointsView*>(command->UserCallbackData)->draw(*command);
}

void PointsView::draw(const ImDrawCmd& command) {
    if (!state_ || state_->view_width <= 0 || state_->view_height <= 0) return;
    const ImDrawData* data = ImGui::GetDrawData();
    const ImVec2 scale = data->FramebufferScale, origin = data->DisplayPos;
    const float fb_height = data->DisplaySize.y * scale.y;
    // Screen rectangles (y down) to GL's framebuffer rectangles (y up).
    auto to_gl = [&](ImVec2 lo, ImVec2 hi) {
        ui::GlViewport v;
        v.x = int(std::lround((lo.x - origin.x) * scale.x));
        v.width = std::max(1, int(std::lround((hi.x - lo.x) * scale.x)));
        v.height = std::max(1, int(std::lround((hi.y - lo.y) * scale.y)));
        v.y = int(std::lround(fb_height - (hi.y - origin.y) * scale.y));
        return v;
    };
    const ui::GlViewport viewport = to_gl(state_->view_min, state_->view_max);
    const ImVec4 clip = command.ClipRect;
    const ui::GlViewport scissor =
        to_gl(ImVec2(std::max(clip.x, state_->view_min.x), std::max(clip.y, state_->view_min.y)),
              ImVec2(std::min(clip.z, state_->view_max.x), std::min(clip.w, state_->view_max.y)));
    // The mapping works in screen units of the view; the renderer scales to its viewport.
    ui::ViewMapping mapping =
        ui::map_view(state_->camera, viewport.width, viewport.height, state_->tiled && !paper_);
    ui::PointDrawStyle style;
    style.radius_px = ui::point_radius_px(*state_, mapping, buffer_.count());
    style.tiled = state_->tiled;
    style.underlay = state_->underlay ? underlay_ : nullptr;
    if (paper_) {
        // The drawing's dot (its diameter is in domain units), times the size slider.
        style.paper = {true, paper_->paper == Paper::White, float(paper_->extent_x),
                       float(paper_->extent_y)};
        style.radius_px = std::clamp(
            float(0.5 * paper_->dot_diameter * mapping.scale) * state_->size_factor, 0.2f, 60.0f);
        style.tiled = false;
        style.underlay = nullptr;
    }
    // Drawn again only when what the view shows changed; else the last drawing is copied.
    const CacheKey key{drawn_sequence_,         colors_version_,     viewport.width,
                       viewport.height,         state_->camera.zoom, state_->camera.center_x,
                       state_->camera.center_y, style.tiled,         style.paper.on,
                       style.radius_px,         style.underlay,      underlay_version_};
    GLint screen = cache_.current_framebuffer();
    if (!(key == cached_)) {
        screen = cache_.begin_drawing(viewport.width, viewport.height);
        const ui::GlViewport whole{0, 0, viewport.width, viewport.height};
        renderer_.draw(whole, whole, mapping, buffer_, style);
        cached_ = key;
        ++redraws_;
    }
    cache_.copy(screen, viewport, scissor);
}

}  // namespace fsot::studio
