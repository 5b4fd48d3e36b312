#pragma once
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <map>
#include <mutex>
#include <thread>
#include <vector>

namespace fsot::studio {

// The thread and schedule the analysis workers (spectra, loss) share: it keeps a set of
// keyed results current off the UI thread, one computation at a time. A key is recomputed
// when its owner says it is stale and at least `interval` has passed since it last started;
// of several due keys, the one that started longest ago goes first.
//
// The owner keeps its inputs and results under this thread's mutex (lock()), calls notify()
// after changing the inputs, and declares its ThrottledThread member last, so that the
// thread ends before the rest of the owner goes.
class ThrottledThread {
  public:
    using Publish = std::function<void()>;  // stores a result; runs with the lock held
    using Task = std::function<Publish()>;  // computes a result; runs without the lock

    struct Owner {
        virtual ~Owner() = default;
        // With the lock held: the keys whose results are out of date.
        virtual std::vector<int> stale_keys() const = 0;
        // With the lock held: a task for `key` holding copies of the inputs it reads.
        virtual Task prepare(int key) = 0;
    };

    // `name`: the thread's name (name_this_thread).
    ThrottledThread(Owner& owner, double interval_seconds, const char* name);
    ~ThrottledThread();
    ThrottledThread(const ThrottledThread&) = delete;
    ThrottledThread& operator=(const ThrottledThread&) = delete;

    std::unique_lock<std::mutex> lock() { return std::unique_lock<std::mutex>(mutex_); }
    void notify() { wake_.notify_all(); }  // the inputs changed (call without the lock)
    void set_interval(double seconds);
    // Called (on the worker thread) after each result is stored: the app wakes its frame
    // loop with it. Set before the first notify().
    void on_publish(std::function<void()> callback);
    // Blocks (up to `timeout_seconds`) until no key is stale and nothing is computing; the
    // throttle does not hold anything back meanwhile. Returns whether it got there.
    bool wait_current(double timeout_seconds);
    std::uint64_t published() const;  // results stored so far
    // Set when the thread is told to end: a task passes it to long computations
    // (SlicedWassersteinOptions::cancel), so that closing the studio never waits for one.
    // What a task returns after that is dropped.
    const std::atomic<bool>* cancel_flag() const { return &cancel_; }

  private:
    using Clock = std::chrono::steady_clock;
    void run(const char* name);

    Owner& owner_;
    mutable std::mutex mutex_;
    std::condition_variable wake_, done_;
    bool stop_ = false, busy_ = false;
    std::atomic<bool> cancel_{false};
    double interval_;
    std::map<int, Clock::time_point> last_start_;
    std::uint64_t published_ = 0;
    std::function<void()> on_publish_;
    std::thread thread_;  // last: starts after every member above exists
};

}  // namespace fsot::studio
