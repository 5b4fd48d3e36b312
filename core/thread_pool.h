#pragma once
#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace fsot {

// A fixed set of worker threads that run one job on every thread and wait for all of them:
// the optimizer's iterations are short, so workers stay alive between them.
class ThreadPool {
  public:
    // Throws an Error naming the count when the system cannot start that many threads.
    explicit ThreadPool(int threads);
    ~ThreadPool();
    ThreadPool(const ThreadPool&) = delete;
    ThreadPool& operator=(const ThreadPool&) = delete;

    int size() const { return static_cast<int>(workers_.size()) + 1; }
    // Runs job(thread) for thread = 0..size()-1 (0 on the calling thread); returns when all are
    // done. An exception thrown by a job is rethrown here.
    void run(const std::function<void(int)>& job);

  private:
    void work(int thread);
    void stop_workers();

    std::vector<std::thread> workers_;
    std::mutex mutex_;
    std::condition_variable start_, done_;
    const std::function<void(int)>* job_ = nullptr;
    unsigned long generation_ = 0;
    int pending_ = 0;
    bool stop_ = false;
    std::exception_ptr error_;
};

}  // namespace fsot
