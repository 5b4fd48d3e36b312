#include "app/studio/spectrum_views.h"

#include <algorithm>
#include <cmath>

#include "app/studio/error_image_rgba.h"

namespace fsot::studio {

void SpectrumViews::sync(const SpectrumWorker& worker,
                         const std::vector<ui::SpectrumSection>& sections) {
    for (const auto& s : sections) {
        auto latest = worker.result(s.id);
        if (!latest) continue;
        Entry& e = entries_[s.id];
        if (e.result == latest) continue;
        e.result = latest;
        if (latest->distance) {
            if (latest->reference && latest->reference != e.density_of) {
                if (!e.density) e.density = std::make_unique<ui::TextureImage>();
                const TargetReference& ref = *latest->reference;
                if (ref.width > 0) e.density->upload_rgba8(ref.width, ref.height, ref.rgba, true);
                e.density_of = latest->reference;
            }
            const float it = float(latest->iteration);
            // A new run (reset, new scene) starts a new history.
            if (!e.history_iteration.empty() && it < e.history_iteration.back()) {
                e.history_iteration.clear();
                e.history_sw2.clear();
            }
            if (e.history_iteration.empty() || it > e.history_iteration.back()) {
                e.history_iteration.push_back(it);
                e.history_sw2.push_back(float(latest->sw2_sqrt_m));
            }
        } else if (latest->error.empty() && latest->width > 0) {
            if (latest->error_tile) upload_error_images(e, *latest->error_tile);
            if (!e.texture) e.texture = std::make_unique<ui::TextureImage>();
            // Nearest filtering: each frequency stays a crisp cell when the image is enlarged.
            e.texture->upload_rgba8(latest->width, latest->width, latest->rgba, false);
        }
    }
    // Forget sections that were closed.
    for (auto it = entries_.begin(); it != entries_.end();)
        it = std::any_of(sections.begin(), sections.end(),
                         [&](auto& s) { return s.id == it->first; })
                 ? std::next(it)
                 : entries_.erase(it);
}

void SpectrumViews::upload_error_images(Entry& e, const ErrorTileCheck& check) {
    const int T = int(std::lround(std::sqrt(double(check.tile.error.size()))));
    auto upload = [T](std::unique_ptr<ui::TextureImage>& texture, const std::vector<double>& image,
                      double limit) {
        if (!texture) texture = std::make_unique<ui::TextureImage>();
        // Nearest filtering: each pixel of the tile stays a crisp square when enlarged.
        texture->upload_rgba8(T, T, error_rgba(image, limit), false);
    };
    e.error_limit = shared_error_limit(check.tile.error, check.white_noise.error);
    e.perceived_limit = shared_error_limit(check.tile.perceived, check.white_noise.perceived);
    upload(e.tile_error, check.tile.error, e.error_limit);
    upload(e.white_error, check.white_noise.error, e.error_limit);
    upload(e.tile_perceived, check.tile.perceived, e.perceived_limit);
    upload(e.white_perceived, check.white_noise.perceived, e.perceived_limit);
}

ui::SpectrumView SpectrumViews::view(int id) const {
    ui::SpectrumView v;
    auto it = entries_.find(id);
    if (it == entries_.end() || !it->second.result) return v;
    const SpectrumResult& r = *it->second.result;
    v.error = r.error;
    v.points = r.points;
    v.iteration = r.iteration;
    v.compute_ms = r.seconds * 1000;
    if (r.points > 0) v.extent = (r.width - 1) / 2.0 / std::sqrt(double(r.points));
    if (r.error.empty() && r.distance) {
        v.distance = true;
        v.sw2_sqrt_m = r.sw2_sqrt_m;
        v.history_iteration = &it->second.history_iteration;
        v.history_sw2 = &it->second.history_sw2;
        v.density = it->second.density.get();
    } else if (r.error.empty()) {
        v.image = it->second.texture.get();
        v.radial = &r.radial;
        v.low_frequency_power = r.low_frequency_power;
    }
    if (r.error.empty() && r.error_tile) error_tile_view(it->second, r, v);
    return v;
}

void SpectrumViews::error_tile_view(const Entry& e, const SpectrumResult& r, ui::SpectrumView& v) {
    const ErrorTileCheck& check = *r.error_tile;
    v.error_tile = true;
    v.tile = check.quality.tile;
    v.spp = check.quality.spp;
    v.extent = (r.width - 1) / 2.0 / check.quality.tile;  // cycles per pixel: 0.5 at the edge
    v.tile_error = e.tile_error.get();
    v.white_error = e.white_error.get();
    v.tile_perceived = e.tile_perceived.get();
    v.white_perceived = e.white_perceived.get();
    v.error_limit = e.error_limit;
    v.perceived_limit = e.perceived_limit;
    v.tile_perceived_rms = check.tile.perceived_rms;
    v.white_perceived_rms = check.white_noise.perceived_rms;
    v.perceived_rms_ratio = check.quality.perceived_rms;
    v.integrands = 2 * check.integrands;
}

std::shared_ptr<const SpectrumResult> SpectrumViews::result(int id) const {
    auto it = entries_.find(id);
    return it == entries_.end() ? nullptr : it->second.result;
}

std::vector<SpectrumJob> SpectrumViews::jobs(const ui::SpectraPanelState& state) {
    std::vector<SpectrumJob> jobs;
    for (const auto& s : state.sections)
        if (s.open && s.expanded) {
            SpectrumJob job{s.id, s.subset, state.resolution, std::nullopt};
            if (s.error_tile) job.error_tile = s.integrand;
            jobs.push_back(job);
        }
    return jobs;
}

}  // namespace fsot::studio
