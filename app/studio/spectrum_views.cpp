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
        if (latest->error.empty() && latest->width > 0) {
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
    if (r.error.empty()) {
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
