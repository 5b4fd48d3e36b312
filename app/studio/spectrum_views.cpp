#include "app/studio/spectrum_views.h"

#include <algorithm>
#include <cmath>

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
    return v;
}

std::shared_ptr<const SpectrumResult> SpectrumViews::result(int id) const {
    auto it = entries_.find(id);
    return it == entries_.end() ? nullptr : it->second.result;
}

std::vector<SpectrumJob> SpectrumViews::jobs(const ui::SpectraPanelState& state) {
    std::vector<SpectrumJob> jobs;
    for (const auto& s : state.sections)
        if (s.open && s.expanded) jobs.push_back({s.id, s.subset, state.resolution});
    return jobs;
}

}  // namespace fsot::studio
