#include "app/studio/loss_worker.h"

#include <algorithm>
#include <utility>

#include "core/analysis/scene_loss.h"

namespace fsot::studio {

LossWorker::LossWorker(int directions) : directions_(directions), thread_([this] { run(); }) {}

LossWorker::~LossWorker() {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        stop_ = true;
    }
    wake_.notify_all();
    thread_.join();
}

void LossWorker::update(std::shared_ptr<const PointSnapshot> points,
                        std::shared_ptr<const Scene> scene, std::uint64_t scene_revision) {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        points_ = std::move(points);
        scene_ = std::move(scene);
        scene_revision_ = scene_revision;
    }
    wake_.notify_all();
}

void LossWorker::set_interval(double seconds) {
    std::lock_guard<std::mutex> lock(mutex_);
    interval_ = std::max(0.0, seconds);
}

std::vector<LossSample> LossWorker::take_samples() {
    std::lock_guard<std::mutex> lock(mutex_);
    return std::exchange(samples_, {});
}

std::string LossWorker::take_error() {
    std::lock_guard<std::mutex> lock(mutex_);
    return std::exchange(error_, {});
}

bool LossWorker::current() const {
    // A scene whose loss failed is not retried until it changes.
    return !points_ || !scene_ || points_->sequence == measured_sequence_ ||
           failed_revision_ == scene_revision_;
}

bool LossWorker::wait_current(double timeout_seconds) {
    std::unique_lock<std::mutex> lock(mutex_);
    const double saved = interval_;
    interval_ = 0;  // waiting means now: the throttle must not hold the measurement back
    wake_.notify_all();
    bool ok = done_.wait_for(lock, std::chrono::duration<double>(timeout_seconds),
                             [&] { return !busy_ && current(); });
    interval_ = saved;
    return ok;
}

void LossWorker::run() {
    std::unique_lock<std::mutex> lock(mutex_);
    for (;;) {
        if (stop_) return;
        if (current()) {
            done_.notify_all();
            wake_.wait(lock);
            continue;
        }
        const Clock::time_point due = last_start_ + std::chrono::duration_cast<Clock::duration>(
                                                        std::chrono::duration<double>(interval_));
        if (Clock::now() < due) {
            wake_.wait_until(lock, due);
            continue;
        }
        const auto points = points_;
        const auto scene = scene_;
        const std::uint64_t revision = scene_revision_;
        last_start_ = Clock::now();
        busy_ = true;
        lock.unlock();
        LossSample sample{points->iteration, points->optimize_seconds, 0.0};
        std::string error;
        try {
            if (targets_revision_ != revision || targets_.size() != scene->classes.size()) {
                targets_.clear();
                for (int t = 0; t < int(scene->classes.size()); ++t)
                    targets_.push_back(class_target(*scene, t));
                targets_revision_ = revision;
            }
            SlicedWassersteinOptions options;
            options.directions = directions_;
            options.toroidal = scene->domain.boundary == Boundary::Toroidal;
            sample.loss = scene_sliced_loss(*scene, points->points, targets_, options);
        } catch (const std::exception& e) {
            error = e.what();
        }
        lock.lock();
        busy_ = false;
        measured_sequence_ = points->sequence;
        if (error.empty()) {
            samples_.push_back(sample);
        } else {
            // The points may trail a new point count by a frame: only a failure that persists
            // for the scene is reported.
            if (points->scene_revision == revision) {
                failed_revision_ = revision;
                error_ = "sliced loss: " + error;
            }
        }
        done_.notify_all();
    }
}

}  // namespace fsot::studio
