#pragma once
#include <map>
#include <memory>
#include <vector>

#include "app/studio/spectrum_worker.h"
#include "ui/spectra_panel.h"
#include "ui/texture_image.h"

namespace fsot::studio {

// The UI side of the spectra: a texture per section, refreshed when the worker publishes
// a new result for it, and the jobs to ask the worker for (open, expanded sections only).
class SpectrumViews {
  public:
    void sync(const SpectrumWorker& worker, const std::vector<ui::SpectrumSection>& sections);
    ui::SpectrumView view(int id) const;
    std::shared_ptr<const SpectrumResult> result(int id) const;

    static std::vector<SpectrumJob> jobs(const ui::SpectraPanelState& state);

  private:
    struct Entry {
        std::shared_ptr<const SpectrumResult> result;
        std::unique_ptr<ui::TextureImage> texture;
        // Distance sections: the density's picture (for the reference it was made from) and
        // the distance at each result since the last start (iterations only grow in one run).
        std::unique_ptr<ui::TextureImage> density;
        std::shared_ptr<const TargetReference> density_of;
        std::vector<float> history_iteration, history_sw2;
        // Error-tile sections: the error and perceived-error images, with the tile and with
        // white noise (each pair on one scale).
        std::unique_ptr<ui::TextureImage> tile_error, white_error, tile_perceived, white_perceived;
        double error_limit = 0, perceived_limit = 0;
    };
    static void upload_error_images(Entry& e, const ErrorTileCheck& check);
    static void error_tile_view(const Entry& e, const SpectrumResult& r, ui::SpectrumView& v);
    std::map<int, Entry> entries_;
};

}  // namespace fsot::studio
