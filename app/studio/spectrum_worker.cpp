#include "app/studio/spectrum_worker.h"

#include <algorithm>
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

SpectrumWorker::SpectrumWorker() : thread_([this] { run(); }) {}

SpectrumWorker::~SpectrumWorker() {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        stop_ = true;
    }
    wake_.notify_all();
    thread_.join();
}

void SpectrumWorker::update(std::vector<SpectrumJob> jobs,
                            std::shared_ptr<const PointSnapshot> points,
                            std::shared_ptr<const Scene> scene, std::uint64_t scene_revision) {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        jobs_ = std::move(jobs);
        points_ = std::move(points);
        scene_ = std::move(scene);
        scene_revision_ = scene_revision;
    }
    wake_.notify_all();
}

void SpectrumWorker::set_interval(double seconds) {
    std::lock_guard<std::mutex> lock(mutex_);
    interval_ = std::max(0.0, seconds);
}

std::shared_ptr<const SpectrumResult> SpectrumWorker::result(int id) const {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = results_.find(id);
    return it == results_.end() ? nullptr : it->second;
}

std::uint64_t SpectrumWorker::results_published() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return published_;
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

bool SpectrumWorker::wait_current(double timeout_seconds) {
    std::unique_lock<std::mutex> lock(mutex_);
    auto all_current = [&] {
        return !busy_ && std::all_of(jobs_.begin(), jobs_.end(),
                                     [&](const SpectrumJob& j) { return current(j); });
    };
    // Waiting means "now": the throttle must not delay a job that is already due.
    double saved = interval_;
    interval_ = 0;
    wake_.notify_all();
    bool ok = done_.wait_for(lock, std::chrono::duration<double>(timeout_seconds), all_current);
    interval_ = saved;
    return ok;
}

void SpectrumWorker::run() {
    std::unique_lock<std::mutex> lock(mutex_);
    for (;;) {
        if (stop_) return;
        // The stale job that started longest ago, if its throttle allows it now.
        const SpectrumJob* next = nullptr;
        Clock::time_point due_at = Clock::time_point::max();
        const Clock::time_point now = Clock::now();
        for (const SpectrumJob& job : jobs_) {
            if (current(job)) continue;
            auto last = last_start_.find(job.id);
            Clock::time_point due =
                last == last_start_.end()
                    ? now
                    : last->second + std::chrono::duration_cast<Clock::duration>(
                                         std::chrono::duration<double>(interval_));
            if (due < due_at) {
                due_at = due;
                next = &job;
            }
        }
        if (!next) {
            done_.notify_all();
            wake_.wait(lock);
            continue;
        }
        if (due_at > now) {
            wake_.wait_until(lock, due_at);
            continue;
        }
        const SpectrumJob job = *next;
        const auto points = points_;
        const auto scene = scene_;
        const std::uint64_t revision = scene_revision_;
        last_start_[job.id] = now;
        busy_ = true;
        lock.unlock();
        std::shared_ptr<SpectrumResult> result = compute(job, *points, *scene);
        result->scene_revision = revision;
        lock.lock();
        busy_ = false;
        results_[job.id] = std::move(result);
        last_resolution_[job.id] = job.resolution;
        ++published_;
        done_.notify_all();
    }
}

}  // namespace fsot::studio
