#include "core/thread_pool.h"

#include <system_error>

#include "core/error.h"

namespace fsot {

ThreadPool::ThreadPool(int threads) {
    try {
        workers_.reserve(threads > 1 ? static_cast<std::size_t>(threads - 1) : 0);
        for (int t = 1; t < threads; ++t) workers_.emplace_back([this, t] { work(t); });
    } catch (const std::exception& e) {
        // The system refused a thread (process or memory limits): stop the ones already started,
        // which would otherwise end the program from the vector's destructor, and say so.
        const std::string reason =
            dynamic_cast<const std::system_error*>(&e) ? e.what() : "out of memory";
        const std::size_t started = workers_.size() + 1;
        stop_workers();
        throw Error("cannot start " + std::to_string(threads) + " threads (the system allowed " +
                    std::to_string(started) + ": " + reason +
                    "); ask for fewer with --threads or optimizer.threads");
    }
}

ThreadPool::~ThreadPool() { stop_workers(); }

void ThreadPool::stop_workers() {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        stop_ = true;
    }
    start_.notify_all();
    for (auto& w : workers_) w.join();
    workers_.clear();
}

void ThreadPool::run(const std::function<void(int)>& job) {
    if (workers_.empty()) {
        job(0);
        return;
    }
    {
        std::lock_guard<std::mutex> lock(mutex_);
        job_ = &job;
        pending_ = static_cast<int>(workers_.size());
        error_ = nullptr;
        ++generation_;
    }
    start_.notify_all();
    std::exception_ptr mine;
    try {
        job(0);
    } catch (...) { mine = std::current_exception(); }
    std::unique_lock<std::mutex> lock(mutex_);
    done_.wait(lock, [this] { return pending_ == 0; });
    job_ = nullptr;
    if (mine) std::rethrow_exception(mine);
    if (error_) std::rethrow_exception(error_);
}

void ThreadPool::work(int thread) {
    unsigned long seen = 0;
    for (;;) {
        const std::function<void(int)>* job;
        {
            std::unique_lock<std::mutex> lock(mutex_);
            start_.wait(lock, [&] { return stop_ || generation_ != seen; });
            if (stop_) return;
            seen = generation_;
            job = job_;
        }
        std::exception_ptr err;
        try {
            (*job)(thread);
        } catch (...) { err = std::current_exception(); }
        std::lock_guard<std::mutex> lock(mutex_);
        if (err && !error_) error_ = err;
        if (--pending_ == 0) done_.notify_one();
    }
}

}  // namespace fsot
