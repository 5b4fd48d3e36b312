#pragma once
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "app/studio/device_positions_source.h"
#include "app/studio/host_copy_policy.h"
#include "app/studio/point_snapshot.h"
#include "core/optimizer.h"

namespace fsot::studio {

using OptimizerFactory =
    std::function<std::unique_ptr<Optimizer>(const Scene&, std::string* notice)>;

struct WorkerMessage {
    bool error = false;
    std::string text;
};

struct OptimizerWorkerStatus {
    bool running = false;
    bool has_optimizer = false;
    std::string description;
    double iterations_per_second = 0;  // wall-clock throughput over the last second
};

// Runs the optimizer on its own thread so that the UI never waits for it. The UI thread
// sends commands (scene edits, play, step, reset) and, once per frame, grants a batch: the
// worker steps for the time budget (or a fixed iteration count), then publishes a snapshot
// of the points. Commands are applied between batches; the latest scene wins.
class OptimizerWorker {
  public:
    explicit OptimizerWorker(OptimizerFactory factory);
    ~OptimizerWorker();
    OptimizerWorker(const OptimizerWorker&) = delete;
    OptimizerWorker& operator=(const OptimizerWorker&) = delete;

    // A new scene: the first creates the optimizer, later ones are live edits (points kept
    // unless the count or dimension changed); a new backend choice recreates the optimizer.
    void set_scene(std::shared_ptr<const Scene> scene, std::uint64_t revision);
    void play();
    void pause();
    bool running() const;
    void step(int iterations);       // runs even while paused
    void reset(std::uint64_t seed);  // white noise from `seed`, iteration 0
    // Goes on from `points` (after the scene already sent, which must have their count).
    void set_points(PointSet points);
    void set_budget_ms(double ms);
    double budget_ms() const;
    // > 0: each batch runs exactly this many iterations instead of a time budget
    // (deterministic headless runs).
    void set_fixed_iterations(int per_batch);
    // > 0: a run that reaches this iteration stops there (the scene's iteration count); Play
    // from there on runs on. 0: no stop.
    void set_stop_at(std::uint64_t iteration);
    // On: snapshots of the CUDA backend also carry the points' device copy (for CUDA-OpenGL
    // interop drawing). Off by default; no effect with other backends.
    void set_device_positions(bool on);

    // Grants one batch (call once a frame). Ignored while paused or while a batch is pending.
    void request_batch();
    // Blocks until every command and granted batch has been carried out.
    void wait_idle();

    // Called on the worker thread after each publication (the app wakes an idle loop).
    void on_publish(std::function<void()> callback);

    std::shared_ptr<const PointSnapshot> latest() const;
    // The latest snapshot with the points on the host (readers: spectra, loss, exports).
    std::shared_ptr<const PointSnapshot> latest_with_host_points() const;
    // Whether anything reads host points now (spectra shown, the loss measured): with a
    // device copy for drawing, host copies are made only then (and when a run pauses).
    void set_host_readers(bool any);
    OptimizerWorkerStatus status() const;
    std::vector<WorkerMessage> take_messages();

  private:
    struct Work {
        std::shared_ptr<const Scene> scene;
        std::uint64_t revision = 0;
        std::optional<std::uint64_t> reset_seed;
        std::optional<PointSet> points;
        int steps = 0;
        bool batch = false;
        double budget_ms = 0;
        int fixed_iterations = 0;
        std::uint64_t stop_at = 0;
        bool final_host_copy = false;
    };
    void run();
    bool has_work() const;  // with mutex_ held
    void carry_out(const Work& work);
    void apply_scene(const Scene& scene);
    // Returns whether the batch reached the stop (the run then pauses).
    bool run_batch(const Work& work);
    void publish(bool final_points = false);
    void post(bool error, std::string text);

    OptimizerFactory factory_;
    // Owned and used by the worker thread only.
    std::unique_ptr<Optimizer> optimizer_;
    BackendChoice backend_ = BackendChoice::Auto;
    bool label_swaps_ = false;  // whether optimizer_ makes them (core/label_swapping_optimizer.h)
    std::uint64_t revision_ = 0;
    std::size_t count_ = 0;  // points of the optimizer's set
    double optimize_seconds_ = 0;
    double seconds_per_iteration_ = 0;  // moving average, sizes the step calls of a batch
    std::uint64_t sequence_ = 0;
    DevicePositionsSource device_positions_;
    HostCopyPolicy host_copy_;
    std::atomic<bool> want_device_positions_{false};  // set from the UI thread

    mutable std::mutex mutex_;
    std::condition_variable wake_, idle_;
    bool stop_ = false, busy_ = false, running_ = false, batch_requested_ = false;
    std::shared_ptr<const Scene> pending_scene_;
    std::uint64_t pending_revision_ = 0;
    std::optional<std::uint64_t> pending_reset_;
    std::optional<PointSet> pending_points_;
    int pending_steps_ = 0;
    double budget_ms_ = 8.0;
    int fixed_iterations_ = 0;
    std::uint64_t stop_at_ = 0;
    std::shared_ptr<const PointSnapshot> latest_, latest_host_;
    bool host_readers_ = true;
    bool final_host_copy_ = false;  // a pause asks for the last points on the host
    OptimizerWorkerStatus status_;
    std::deque<std::pair<double, std::uint64_t>> throughput_;  // (time, iteration) samples
    std::vector<WorkerMessage> messages_;
    std::function<void()> on_publish_;

    std::thread thread_;  // last: starts after every member above exists
};

}  // namespace fsot::studio
