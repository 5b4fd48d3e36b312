#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/point_set.h"
#include "ui/gl_object.h"

namespace fsot::ui {

// The points as the renderer reads them: per-instance positions (two floats: the first two
// coordinates) and colours (RGBA8, alpha 0 hides a point), in index order.
//
// Positions arrive by the host-copy path, `upload_positions`, from a snapshot the optimizer
// worker published: the CPU backend's only path and every backend's fallback.
//
// With the CUDA backend they may instead be written on the device (CUDA-OpenGL interop,
// app/studio/points_view.cpp): `position_buffer()` is a plain GL buffer of `count()` float
// pairs sized by `resize`, which CUDA registers, maps, fills and unmaps before the renderer
// draws. A registration holds for one storage of the buffer: `position_storage()` changes
// whenever the storage is re-specified. The renderer cannot tell which path filled it.
class PointBuffer {
  public:
    PointBuffer();

    // Sizes both buffers for `count` points (contents undefined until written).
    void resize(std::size_t count);
    void upload_positions(const PointSet& points);
    // One RGBA8 word per point (R in the lowest byte); sizes must match `count()`.
    void upload_colors(const std::vector<std::uint32_t>& rgba);

    GLuint position_buffer() const { return positions_.id(); }
    GLuint color_buffer() const { return colors_.id(); }
    std::size_t count() const { return count_; }
    std::uint64_t position_storage() const { return position_storage_; }

  private:
    GlBuffer positions_, colors_;
    std::size_t count_ = 0;
    std::uint64_t position_storage_ = 0;  // counts glBufferData calls on the positions
    std::vector<float> staging_;          // reused between uploads
};

}  // namespace fsot::ui
