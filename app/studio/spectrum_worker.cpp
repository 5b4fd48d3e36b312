#include "app/studio/spectrum_worker.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "app/backend.h"
#include "app/studio/spectrum_image.h"
#include "core/error.h"

namespace fsot::studio {
namespace {

std::shared_ptr<SpectrumResult> compute(const SpectrumJob& job, const PointSnapshot& snapshot,
                                        const Scene& scene) {
    auto r = std::make_shared<SpectrumResult>();
    r->id = job.id;
    r->snapshot_sequence = snapshot.sequence;
    r->iteration = snapshot.iteration;
    const auto start = std::chrono::steady_clock::now();
    try {
        if (snapshot.points.dim < 2) throw Error("spectra need points of dimension 2 or more");
        PointSet subset = gather(snapshot.points, select_subset(scene, job.subset));
        r->points = subset.size();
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
    } catch (const std::exception& e) {
        r->error = e.what();
    }
    r->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return r;
}

}  // namespace

SpectrumWorker::SpectrumWorker() : thread_(*this, 0.25) {}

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
    auto res = last_resolution_.find(job.id);
    return it->second->snapshot_sequence == points_->sequence &&
           it->second->scene_revision == scene_revision_ && res != last_resolution_.end() &&
           res->second == job.resolution;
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
    return [this, job, points = points_, scene = scene_, revision = scene_revision_] {
        std::shared_ptr<SpectrumResult> result = compute(job, *points, *scene);
        result->scene_revision = revision;
        return [this, job, result] {
            results_[job.id] = result;
            last_resolution_[job.id] = job.resolution;
        };
    };
}

}  // namespace fsot::studio
