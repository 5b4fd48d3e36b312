#include "app/studio/loss_worker.h"

#include <utility>

#include "core/analysis/scene_loss.h"
#include "core/error.h"

namespace fsot::studio {

LossWorker::LossWorker(int directions)
    : directions_(directions), thread_(*this, 0.5, "fsot-loss") {}

void LossWorker::update(std::shared_ptr<const PointSnapshot> points,
                        std::shared_ptr<const Scene> scene, std::uint64_t scene_revision) {
    {
        auto lock = thread_.lock();
        points_ = std::move(points);
        scene_ = std::move(scene);
        scene_revision_ = scene_revision;
    }
    thread_.notify();
}

std::vector<LossSample> LossWorker::take_samples() {
    auto lock = thread_.lock();
    return std::exchange(samples_, {});
}

std::string LossWorker::take_error() {
    auto lock = thread_.lock();
    return std::exchange(error_, {});
}

std::vector<int> LossWorker::stale_keys() const {
    // A scene whose loss failed is not retried until it changes.
    const bool current = !points_ || !scene_ || points_->sequence == measured_sequence_ ||
                         failed_revision_ == scene_revision_;
    return current ? std::vector<int>{} : std::vector<int>{0};
}

ThrottledThread::Task LossWorker::prepare(int) {
    return [this, points = points_, scene = scene_, revision = scene_revision_] {
        LossSample sample{points->iteration, points->optimize_seconds, 0.0};
        std::string error;
        try {
            if (!loss_ || loss_revision_ != revision) {
                loss_.reset();
                std::vector<ProjectedTarget> targets;
                for (int t = 0; t < int(scene->classes.size()); ++t) {
                    if (thread_.cancel_flag()->load()) throw Cancelled();  // images load slowly
                    targets.push_back(class_target(*scene, t));
                }
                SlicedWassersteinOptions options;
                options.directions = directions_;
                options.toroidal = scene->domain.boundary == Boundary::Toroidal;
                options.cancel = thread_.cancel_flag();
                loss_ = std::make_unique<SceneLoss>(*scene, targets, options);
                loss_revision_ = revision;
            }
            sample.loss = (*loss_)(points->points);
        } catch (const std::exception& e) { error = e.what(); }
        return [this, points, revision, sample, error] {
            measured_sequence_ = points->sequence;
            if (error.empty()) {
                samples_.push_back(sample);
            } else if (points->scene_revision == revision) {
                // The points may trail a new point count by a frame: only a failure that
                // persists for the scene is reported.
                failed_revision_ = revision;
                error_ = "sliced loss: " + error;
            }
        };
    };
}

}  // namespace fsot::studio
