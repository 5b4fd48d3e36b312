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
    void set_budget_ms(double ms);
    double budget_ms() const;
    // > 0: each batch runs exactly this many iterations instead of a time budget
    // (deterministic headless runs).
    void set_fixed_iterations(int per_batch);
    // On: snapshots of the CUDA backend also carry the points' device copy (for CUDA-OpenGL
    // interop drawing). Off by default; no effect with other backends.
    void set_device_positions(bool on);

    // Grants one batch (call once a frame). Ignored while paused or while a batch is pending.
    void request_batch();
    // Blocks until every command and granted batch has been carried out.
    void wait_idle();

    std::shared_ptr<const PointSnapshot> latest() const;
    OptimizerWorkerStatus status() const;
    std::vector<WorkerMessage> take_messages();

  private:
    struct Work {
        std::shared_ptr<const Scene> scene;
        std::uint64_t revision = 0;
        std::optional<std::uint64_t> reset_seed;
        int steps = 0;
        bool batch = false;
        double budget_ms = 0;
        int fixed_iterations = 0;
    };
    void run();
    bool has_work() const;  // with mutex_ held
    void carry_out(const Work& work);
    void apply_scene(const Scene& scene);
    void run_batch(const Work& work);
    void publish();
    void post(bool error, std::string text);

    OptimizerFactory factory_;
    // Owned and used by the worker thread only.
    std::unique_ptr<Optimizer> optimizer_;
    BackendChoice backend_ = BackendChoice::Auto;
    std::uint64_t revision_ = 0;
    double optimize_seconds_ = 0;
    double seconds_per_iteration_ = 0;  // moving average, sizes the step calls of a batch
    std::uint64_t sequence_ = 0;
    DevicePositionsSource device_positions_;
    std::atomic<bool> want_device_positions_{false};  // set from the UI thread

    mutable std::mutex mutex_;
    std::condition_variable wake_, idle_;
    bool stop_ = false, busy_ = false, running_ = false, batch_requested_ = false;
    std::shared_ptr<const Scene> pending_scene_;
    std::uint64_t pending_revision_ = 0;
    std::optional<std::uint64_t> pending_reset_;
    int pending_steps_ = 0;
    double budget_ms_ = 8.0;
    int fixed_iterations_ = 0;
    std::shared_ptr<const PointSnapshot> latest_;
    OptimizerWorkerStatus status_;
    std::deque<std::pair<double, std::uint64_t>> throughput_;  // (time, iteration) samples
    std::vector<WorkerMessage> messages_;

    std::thread thread_;  // last: starts after every member above exists
};

}  // namespace fsot::studio
