#include "app/studio/throttled_thread.h"

#include <algorithm>

#include "app/studio/thread_priority.h"
#include "core/error.h"

namespace fsot::studio {

ThrottledThread::ThrottledThread(Owner& owner, double interval_seconds, const char* name)
    : owner_(owner),
      interval_(std::max(0.0, interval_seconds)),
      thread_([this, name] { run(name); }) {}

ThrottledThread::~ThrottledThread() {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        stop_ = true;
    }
    cancel_ = true;
    wake_.notify_all();
    thread_.join();
}

void ThrottledThread::set_interval(double seconds) {
    std::lock_guard<std::mutex> lock(mutex_);
    interval_ = std::max(0.0, seconds);
}

void ThrottledThread::on_publish(std::function<void()> callback) {
    std::lock_guard<std::mutex> lock(mutex_);
    on_publish_ = std::move(callback);
}

std::uint64_t ThrottledThread::published() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return published_;
}

bool ThrottledThread::wait_current(double timeout_seconds) {
    std::unique_lock<std::mutex> lock(mutex_);
    const double saved = interval_;
    interval_ = 0;  // waiting means now: the throttle must not delay a key that is due
    wake_.notify_all();
    const bool ok = done_.wait_for(lock, std::chrono::duration<double>(timeout_seconds),
                                   [&] { return !busy_ && owner_.stale_keys().empty(); });
    interval_ = saved;
    return ok;
}

void ThrottledThread::run(const char* name) {
    name_this_thread(name);
    lower_thread_priority();
    std::unique_lock<std::mutex> lock(mutex_);
    for (;;) {
        if (stop_) return;
        int next = -1;
        Clock::time_point due_at = Clock::time_point::max();
        const Clock::time_point now = Clock::now();
        for (int key : owner_.stale_keys()) {
            auto last = last_start_.find(key);
            const Clock::time_point due =
                last == last_start_.end()
                    ? now
                    : last->second + std::chrono::duration_cast<Clock::duration>(
                                         std::chrono::duration<double>(interval_));
            if (due < due_at) {
                due_at = due;
                next = key;
            }
        }
        if (next < 0) {
            done_.notify_all();
            wake_.wait(lock);
            continue;
        }
        if (due_at > now) {
            wake_.wait_until(lock, due_at);
            continue;
        }
        last_start_[next] = now;
        busy_ = true;
        Task task = owner_.prepare(next);
        lock.unlock();
        Publish publish;
        try {
            publish = task();
        } catch (const Cancelled&) {}
        lock.lock();
        busy_ = false;
        if (stop_) return;  // a task cut short by the cancel flag: nothing to store
        publish();
        ++published_;
        if (on_publish_) on_publish_();
        done_.notify_all();
    }
}

}  // namespace fsot::studio
