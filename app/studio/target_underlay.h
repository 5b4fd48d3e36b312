#pragma once
#include <cstdint>
#include <future>
#include <string>
#include <vector>

#include "core/scene.h"
#include "ui/texture_image.h"

namespace fsot::studio {

// A target density as an 8-bit image (row 0 at the top), normalised to its maximum.
struct UnderlayImage {
    int width = 0, height = 0;
    // The image's own size (its rectangle is the bottom left content_width x content_height
    // pixels: the density is 0 outside it).
    int content_width = 0, content_height = 0;
    std::vector<std::uint8_t> values;
    std::string error;  // why there is none
};

// The density the points view shows under the points: the target of `class_index`, or
// when that one is uniform, the first class with an image target; mixtures are summed with
// their weights. Empty when every target is uniform.
UnderlayImage make_underlay(const Scene& scene, int class_index);

// Loads the underlay off the UI thread whenever the targets change; the view keeps the
// previous texture until the new one is ready (a target image can take a while to read).
class TargetUnderlay {
  public:
    // Call once a frame; starts a load when the scene's targets or the class changed.
    void update(const Scene& scene, int class_index);
    // Null when there is nothing to show.
    const ui::TextureImage* texture() const { return has_image_ ? &texture_ : nullptr; }
    bool available() const { return has_image_; }
    // Changes whenever the texture's content does.
    std::uint64_t version() const { return version_; }
    // A load is on its way (the app polls for it instead of idling).
    bool loading() const { return loading_.valid(); }
    // Error of the last load, once (for the notice log).
    std::string take_error() { return std::exchange(error_, {}); }

  private:
    std::string key_;
    std::future<UnderlayImage> loading_;
    ui::TextureImage texture_;
    bool has_image_ = false;
    std::uint64_t version_ = 0;
    std::string error_;
};

}  // namespace fsot::studio
