#include "app/studio/spectrum_worker.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "app/backend/backend.h"
#include "app/studio/spectrum_rgba.h"
#include "core/analysis/error_tile_files.h"
#include "core/analysis/scene_loss.h"
#include "core/error.h"

namespace fsot::studio {
namespace {

// The density of class t as ink on paper (dark = dense), cut to the image's rectangle.
void density_picture(const Scene& scene, int t, TargetReference& out) {
    const UnderlayImage u = make_underlay(scene, t);
    if (!u.error.empty()) throw Error(u.error);
    const int w = u.content_width, h = u.content_height, top = u.height - h;
    out.width = w;
    out.height = h;
    out.rgba.resize(std::size_t(w) * h * 4);
    for (int row = 0; row < h; ++row)
        for (int col = 0; col < w; ++col) {
            const std::uint8_t v = 255 - u.values[std::size_t(top + row) * u.width + col];
            std::uint8_t* px = &out.rgba[(std::size_t(row) * w + col) * 4];
            px[0] = px[1] = px[2] = v;
            px[3] = 255;
        }
}

std::shared_ptr<const TargetReference> target_reference(
    const Scene& scene, int t, std::size_t m, std::uint64_t revision,
    const std::shared_ptr<const TargetReference>& previous, const std::atomic<bool>* cancel) {
    if (previous && previous->scene_revision == revision && previous->class_index == t &&
        previous->points == m)
        return previous;
    auto ref = std::make_shared<TargetReference>();
    ref->scene_revision = revision;
    ref->class_index = t;
    ref->points = m;
    const ProjectedTarget target = class_target(scene, t, std::max<std::size_t>(1 << 16, 16 * m));
    ref->distance = std::make_shared<SlicedDistanceReference>(
        target, m, SlicedWassersteinOptions{kStudioDistanceDirections, false, cancel});
    density_picture(scene, t, *ref);
    return ref;
}

// The test integrand rendered with the tile and with the white noise the optimizer starts
// from (the scene's seed), and the tile's error spectrum over random integrands.
void error_tile_result(const SpectrumJob& job, const PointSnapshot& snapshot, const Scene& scene,
                       SpectrumResult& r) {
    const PointSet white = white_noise(scene.points.count, scene.domain.dim, scene.optimizer.seed);
    auto check = std::make_shared<ErrorTileCheck>(
        error_tile_check(scene, snapshot.points, white, *job.error_tile,
                         studio_error_tile_integrands(scene.points.tile)));
    const PowerSpectrum spectrum = error_tile_spectrum(check->quality);
    r.points = snapshot.points.size();
    r.width = spectrum.width();
    r.rgba = spectrum_rgba(spectrum);
    r.radial = radial_average(spectrum);
    r.low_frequency_power = check->quality.low_frequency_power;
    r.error_tile = std::move(check);
}

std::shared_ptr<SpectrumResult> compute(const SpectrumJob& job, const PointSnapshot& snapshot,
                                        const Scene& scene, std::uint64_t revision,
                                        const std::shared_ptr<const TargetReference>& previous,
                                        const std::atomic<bool>* cancel) {
    auto r = std::make_shared<SpectrumResult>();
    r->id = job.id;
    r->snapshot_sequence = snapshot.sequence;
    r->iteration = snapshot.iteration;
    const auto start = std::chrono::steady_clock::now();
    try {
        if (job.error_tile) {
            error_tile_result(job, snapshot, scene, *r);
            r->seconds =
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            return r;
        }
        if (snapshot.points.dim < 2) throw Error("spectra need points of dimension 2 or more");
        PointSet subset = gather(snapshot.points, select_subset(scene, job.subset));
        r->points = subset.size();
        r->target_class = distance_class(scene, job.subset);
        if (r->target_class >= 0) {  // a distance needs one point, a spectrum two
            if (subset.size() == 0) throw Error("this subset has no points");
            r->distance = true;
            r->reference =
                target_reference(scene, r->target_class, subset.size(), revision, previous, cancel);
            r->sw2_sqrt_m =
                std::sqrt(r->reference->distance->squared(subset) * double(subset.size()));
            r->seconds =
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            return r;
        }
        if (subset.size() < 2) throw Error("this subset has fewer than 2 points");
        SpectrumOptions options;
        options.radius =
            std::max(8, int(std::lround(job.resolution * std::sqrt(double(subset.size())))));
        // The GPU only when the optimizer is there already: a CPU run never starts CUDA.
        PowerSpectrum spectrum = snapshot.on_gpu ? power_spectrum_on_best_device(subset, options)
                                                 : power_spectrum(subset, options);
        r->width = spectrum.width();
        r->rgba = spectrum_rgba(spectrum);
        r->radial = radial_average(spectrum);
        r->low_frequency_power = low_frequency_power(spectrum);
    } catch (const std::exception& e) { r->error = e.what(); }
    r->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return r;
}

}  // namespace

int studio_error_tile_integrands(int tile) {
    const int pixels = std::max(1, tile * tile);
    return std::clamp((1 << 18) / pixels, 16, 64);
}

int distance_class(const Scene& scene, const SubsetSpec& subset) {
    const int n = int(scene.classes.size());
    if (scene.points.coordinate != ClassCoordinate::Index) return -1;
    if (subset.kind == SubsetSpec::Kind::Subclass)
        return subset.class_index >= 0 && subset.class_index < n &&
                       !scene.classes[subset.class_index].target.is_uniform()
                   ? subset.class_index
                   : -1;
    if (subset.kind != SubsetSpec::Kind::All) return -1;
    // All points follow a class's target when that class holds every point (a stippling's
    // union of all its inks, its last class).
    for (int t = n - 1; t >= 0; --t) {
        if (scene.classes[t].target.is_uniform()) continue;
        if (select_subset(scene, SubsetSpec::subclass(scene, t, 0.0)).size() == scene.points.count)
            return t;
    }
    return -1;
}

SpectrumWorker::SpectrumWorker() : thread_(*this, 0.25, "fsot-spectra") {}

void SpectrumWorker::update(std::vector<SpectrumJob> jobs,
                            std::shared_ptr<const PointSnapshot> points,
                            std::shared_ptr<const Scene> scene, std::uint64_t scene_revision) {
    {
        auto lock = thread_.lock();
        jobs_ = std::move(jobs);
        points_ = std::move(points);
        scene_ = std::move(scene);
        scene_revision_ = scene_revision;
    }
    thread_.notify();
}

std::shared_ptr<const SpectrumResult> SpectrumWorker::result(int id) const {
    auto lock = thread_.lock();
    auto it = results_.find(id);
    return it == results_.end() ? nullptr : it->second;
}

bool SpectrumWorker::current(const SpectrumJob& job) const {
    if (!points_ || !scene_) return true;  // nothing to compute from yet
    auto it = results_.find(job.id);
    if (it == results_.end()) return false;
    auto last = last_job_.find(job.id);
    return it->second->snapshot_sequence == points_->sequence &&
           it->second->scene_revision == scene_revision_ && last != last_job_.end() &&
           last->second.error_tile == job.error_tile &&
           (job.error_tile || last->second.resolution == job.resolution);  // tiles: all of |k|
}

std::vector<int> SpectrumWorker::stale_keys() const {
    std::vector<int> stale;
    for (const SpectrumJob& job : jobs_)
        if (!current(job)) stale.push_back(job.id);
    return stale;
}

ThrottledThread::Task SpectrumWorker::prepare(int id) {
    SpectrumJob job;
    for (const SpectrumJob& j : jobs_)
        if (j.id == id) job = j;
    std::shared_ptr<const TargetReference> previous;
    if (auto it = results_.find(id); it != results_.end()) previous = it->second->reference;
    return [this, job, points = points_, scene = scene_, revision = scene_revision_, previous] {
        std::shared_ptr<SpectrumResult> result =
            compute(job, *points, *scene, revision, previous, thread_.cancel_flag());
        result->scene_revision = revision;
        return [this, job, result] {
            results_[job.id] = result;
            last_job_[job.id] = job;
        };
    };
}

}  // namespace fsot::studio
