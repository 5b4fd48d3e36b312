#include "ui/point_buffer.h"

#include "core/error.h"

namespace fsot::ui {

PointBuffer::PointBuffer() : positions_(GlBuffer::create()), colors_(GlBuffer::create()) {}

void PointBuffer::resize(std::size_t count) {
    if (count == count_) return;
    count_ = count;
    glBindBuffer(GL_ARRAY_BUFFER, positions_.id());
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(count * 2 * sizeof(float)), nullptr, GL_STREAM_DRAW);
    ++position_storage_;
    glBindBuffer(GL_ARRAY_BUFFER, colors_.id());
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(count * sizeof(std::uint32_t)), nullptr,
                 GL_DYNAMIC_DRAW);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
}

void PointBuffer::upload_positions(const PointSet& points) {
    const std::size_t n = points.size();
    resize(n);
    staging_.resize(n * 2);
    for (std::size_t i = 0; i < n; ++i) {
        staging_[2 * i] = float(points.at(i, 0));
        // A 1D set is drawn along the middle of the square.
        staging_[2 * i + 1] = points.dim > 1 ? float(points.at(i, 1)) : 0.5f;
    }
    glBindBuffer(GL_ARRAY_BUFFER, positions_.id());
    // Orphan, then fill: the driver need not wait for draws still reading the old data.
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(n * 2 * sizeof(float)), nullptr, GL_STREAM_DRAW);
    ++position_storage_;
    glBufferSubData(GL_ARRAY_BUFFER, 0, GLsizeiptr(n * 2 * sizeof(float)), staging_.data());
    glBindBuffer(GL_ARRAY_BUFFER, 0);
}

void PointBuffer::upload_colors(const std::vector<std::uint32_t>& rgba) {
    if (rgba.size() != count_)
        throw Error("point colours: " + std::to_string(rgba.size()) + " colours for " +
                    std::to_string(count_) + " points");
    glBindBuffer(GL_ARRAY_BUFFER, colors_.id());
    glBufferSubData(GL_ARRAY_BUFFER, 0, GLsizeiptr(rgba.size() * sizeof(std::uint32_t)),
                    rgba.data());
    glBindBuffer(GL_ARRAY_BUFFER, 0);
}

}  // namespace fsot::ui
