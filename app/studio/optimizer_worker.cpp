#include "app/studio/optimizer_worker.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <utility>

#include "app/backend/backend.h"
#include "app/studio/thread_priority.h"
#include "core/error.h"

namespace fsot::studio {
namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) {
    return std::chrono::duration<double>(Clock::now() - t).count();
}
double now_seconds() {
    return std::chrono::duration<double>(Clock::now().time_since_epoch()).count();
}

}  // namespace

OptimizerWorker::OptimizerWorker(OptimizerFactory factory)
    : factory_(std::move(factory)), thread_([this] { run(); }) {}

OptimizerWorker::~OptimizerWorker() {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        stop_ = true;
    }
    wake_.notify_all();
    thread_.join();
}

void OptimizerWorker::set_scene(std::shared_ptr<const Scene> scene, std::uint64_t revision) {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        // Points meant for an older scene of another size (a stippling's start sent just
        // before an undo of its point count) can never fit this one: they are dropped.
        if (pending_points_ && scene && pending_points_->size() != scene->points.count)
            pending_points_.reset();
        pending_scene_ = std::move(scene);
        pending_revision_ = revision;
    }
    wake_.notify_all();
}

void OptimizerWorker::play() {
    std::lock_guard<std::mutex> lock(mutex_);
    running_ = true;
    status_.running = true;
}

void OptimizerWorker::pause() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (running_) final_host_copy_ = true;
    running_ = false;
    status_.running = false;
    batch_requested_ = false;
    throughput_.clear();
    status_.iterations_per_second = 0;
}

bool OptimizerWorker::running() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return running_;
}

void OptimizerWorker::step(int iterations) {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        pending_steps_ += std::max(0, iterations);
    }
    wake_.notify_all();
}

void OptimizerWorker::reset(std::uint64_t seed) {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        pending_reset_ = seed;
    }
    wake_.notify_all();
}

void OptimizerWorker::set_points(PointSet points) {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        pending_points_ = std::move(points);
    }
    wake_.notify_all();
}

void OptimizerWorker::set_budget_ms(double ms) {
    std::lock_guard<std::mutex> lock(mutex_);
    budget_ms_ = std::clamp(ms, 0.5, 1000.0);
}

double OptimizerWorker::budget_ms() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return budget_ms_;
}

void OptimizerWorker::set_fixed_iterations(int per_batch) {
    std::lock_guard<std::mutex> lock(mutex_);
    fixed_iterations_ = std::max(0, per_batch);
}

void OptimizerWorker::set_stop_at(std::uint64_t iteration) {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_at_ = iteration;
}

void OptimizerWorker::on_publish(std::function<void()> callback) {
    std::lock_guard<std::mutex> lock(mutex_);
    on_publish_ = std::move(callback);
}

void OptimizerWorker::set_device_positions(bool on) { want_device_positions_ = on; }

void OptimizerWorker::request_batch() {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        if (!running_) return;
        batch_requested_ = true;
    }
    wake_.notify_all();
}

void OptimizerWorker::wait_idle() {
    std::unique_lock<std::mutex> lock(mutex_);
    idle_.wait(lock, [&] { return !busy_ && !has_work(); });
}

std::shared_ptr<const PointSnapshot> OptimizerWorker::latest() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return latest_;
}

std::shared_ptr<const PointSnapshot> OptimizerWorker::latest_with_host_points() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return latest_host_;
}

void OptimizerWorker::set_host_readers(bool any) {
    std::lock_guard<std::mutex> lock(mutex_);
    host_readers_ = any;
}

OptimizerWorkerStatus OptimizerWorker::status() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return status_;
}

std::vector<WorkerMessage> OptimizerWorker::take_messages() {
    std::lock_guard<std::mutex> lock(mutex_);
    return std::exchange(messages_, {});
}

bool OptimizerWorker::has_work() const {
    return pending_scene_ || pending_reset_ || pending_points_ || pending_steps_ > 0 ||
           (running_ && batch_requested_) ||
           (final_host_copy_ && latest_ && !latest_->has_host_points);
}

void OptimizerWorker::run() {
    name_this_thread("fsot-optimizer");
    lower_thread_priority();  // the optimizer's own threads start from here and inherit both
    std::unique_lock<std::mutex> lock(mutex_);
    for (;;) {
        wake_.wait(lock, [&] { return stop_ || has_work(); });
        if (stop_) return;
        Work work;
        work.scene = std::exchange(pending_scene_, nullptr);
        work.revision = pending_revision_;
        work.reset_seed = std::exchange(pending_reset_, std::nullopt);
        work.points = std::exchange(pending_points_, std::nullopt);
        work.steps = std::exchange(pending_steps_, 0);
        work.batch = running_ && batch_requested_;
        work.final_host_copy = std::exchange(final_host_copy_, false);
        batch_requested_ = false;
        work.budget_ms = budget_ms_;
        work.fixed_iterations = fixed_iterations_;
        work.stop_at = stop_at_;
        busy_ = true;
        lock.unlock();
        carry_out(work);
        lock.lock();
        busy_ = false;
        idle_.notify_all();
    }
}

void OptimizerWorker::carry_out(const Work& work) {
    try {
        bool changed = false;
        if (work.scene) {
            apply_scene(*work.scene);
            revision_ = work.revision;
            changed = true;
        }
        if (optimizer_ && work.reset_seed) {
            optimizer_->reset(*work.reset_seed);
            optimize_seconds_ = 0;
            changed = true;
        }
        if (optimizer_ && work.points) {
            optimizer_->set_points(*work.points);
            count_ = work.points->size();
            changed = true;
        }
        if (optimizer_ && work.steps > 0) {
            Clock::time_point start = Clock::now();
            optimizer_->step(work.steps);
            optimizer_->finish();
            optimize_seconds_ += seconds_since(start);
            changed = true;
        }
        if (optimizer_ && work.batch) {
            changed = true;
            if (run_batch(work)) {
                post(false, "reached " + std::to_string(work.stop_at) +
                                " iterations, the scene's count: paused (Play runs on)");
                std::lock_guard<std::mutex> lock(mutex_);
                running_ = false;
                status_.running = false;
                batch_requested_ = false;
            }
        }
        if (optimizer_ && (changed || work.final_host_copy)) publish(work.final_host_copy);
    } catch (const std::exception& e) {
        // The optimizer keeps its previous state; the app shows the message and keeps running.
        post(true, e.what());
        std::lock_guard<std::mutex> lock(mutex_);
        running_ = false;
        status_.running = false;
    }
}

void OptimizerWorker::apply_scene(const Scene& scene) {
    count_ = scene.points.count;
    if (optimizer_ && scene.optimizer.backend == backend_ &&
        scene.optimizer.label_swaps == label_swaps_) {
        optimizer_->set_scene(scene);
        return;
    }
    std::string notice;
    std::unique_ptr<Optimizer> fresh = factory_(scene, &notice);
    // A backend switch (or label swaps turned on or off) keeps the points when they still fit the
    // scene.
    if (optimizer_) {
        PointSet points = optimizer_->points();
        if (points.size() == scene.points.count && points.dim == scene.domain.dim)
            fresh->set_points(points);
    }
    optimizer_ = std::move(fresh);
    backend_ = scene.optimizer.backend;
    label_swaps_ = scene.optimizer.label_swaps;
    optimize_seconds_ = 0;
    if (!notice.empty()) post(false, notice);
    std::lock_guard<std::mutex> lock(mutex_);
    status_.has_optimizer = true;
    status_.description = optimizer_->description();
}

bool OptimizerWorker::run_batch(const Work& work) {
    const Clock::time_point start = Clock::now();
    // A run that starts below the stop ends exactly on it.
    const std::uint64_t first = optimizer_->iteration();
    const bool stops = work.stop_at > first;
    auto left = [&] { return stops ? double(work.stop_at - optimizer_->iteration()) : 1e18; };
    if (work.fixed_iterations > 0) {
        optimizer_->step(int(std::min(double(work.fixed_iterations), left())));
        optimizer_->finish();
    } else {
        // Step in chunks sized from the measured cost of an iteration, so that a batch ends
        // near the budget without calling step() once per (cheap) iteration.
        const double budget = work.budget_ms / 1000.0;
        for (;;) {
            double elapsed = seconds_since(start);
            if (elapsed >= budget || left() <= 0) break;
            int chunk = 1;
            if (seconds_per_iteration_ > 0)
                chunk = int(std::clamp((budget - elapsed) / seconds_per_iteration_, 1.0, 4096.0));
            chunk = int(std::min(double(chunk), left()));
            Clock::time_point t = Clock::now();
            optimizer_->step(chunk);
            optimizer_->finish();  // the budget bounds finished work, not queued work
            double per = seconds_since(t) / chunk;
            seconds_per_iteration_ =
                seconds_per_iteration_ > 0 ? 0.7 * seconds_per_iteration_ + 0.3 * per : per;
        }
    }
    optimize_seconds_ += seconds_since(start);
    return stops && optimizer_->iteration() >= work.stop_at;
}

void OptimizerWorker::publish(bool final_points) {
    auto snapshot = std::make_shared<PointSnapshot>();
    if (want_device_positions_)
        snapshot->device_positions = device_positions_.copy_from(*optimizer_);
    bool readers = true;
    {
        std::lock_guard<std::mutex> lock(mutex_);
        readers = host_readers_;
    }
    snapshot->has_host_points =
        host_copy_.due(now_seconds(), snapshot->device_positions != nullptr, readers, final_points);
    if (snapshot->has_host_points) snapshot->points = optimizer_->points();
    snapshot->count = snapshot->has_host_points ? snapshot->points.size() : count_;
    snapshot->iteration = optimizer_->iteration();
    snapshot->displacement = optimizer_->last_displacement();
    snapshot->scene_revision = revision_;
    snapshot->optimize_seconds = optimize_seconds_;
    snapshot->sequence = ++sequence_;
    snapshot->on_gpu = runs_on_gpu(*optimizer_);
    const double now = now_seconds();
    std::lock_guard<std::mutex> lock(mutex_);
    // Throughput over about the last second of wall time.
    if (!throughput_.empty() && snapshot->iteration < throughput_.back().second)
        throughput_.clear();
    throughput_.push_back({now, snapshot->iteration});
    while (throughput_.size() > 2 && now - throughput_[1].first >= 1.0) throughput_.pop_front();
    if (throughput_.size() >= 2 && now > throughput_.front().first)
        status_.iterations_per_second =
            double(throughput_.back().second - throughput_.front().second) /
            (now - throughput_.front().first);
    if (snapshot->has_host_points) latest_host_ = snapshot;
    latest_ = std::move(snapshot);
    if (on_publish_) on_publish_();
}

void OptimizerWorker::post(bool error, std::string text) {
    std::lock_guard<std::mutex> lock(mutex_);
    messages_.push_back({error, std::move(text)});
    if (on_publish_) on_publish_();
}

}  // namespace fsot::studio
