// ThreadPool (core/thread_pool.h): every thread runs each job once, and an exception thrown by
// any worker reaches the caller of run(), after which the pool keeps working.
#include <atomic>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/thread_pool.h"
#include "tests/catch.h"

using namespace fsot;

TEST_CASE("a thread pool runs the job once on every thread") {
    for (int threads : {1, 2, 5}) {
        ThreadPool pool(threads);
        for (int round = 0; round < 20; ++round) {
            std::vector<std::atomic<int>> runs(threads);
            pool.run([&](int t) { ++runs[t]; });
            for (int t = 0; t < threads; ++t) CHECK(runs[t] == 1);
        }
    }
}

TEST_CASE("exceptions thrown in thread pool workers reach the caller, and the pool goes on") {
    ThreadPool pool(4);
    for (int thrower = 0; thrower < 4; ++thrower) {
        INFO("thread " << thrower << " throws");
        std::atomic<int> finished{0};
        try {
            pool.run([&](int t) {
                if (t == thrower) throw Error("job failed on thread " + std::to_string(t));
                ++finished;
            });
            FAIL("run() returned normally");
        } catch (const Error& e) {
            CHECK(std::string(e.what()) == "job failed on thread " + std::to_string(thrower));
        }
        CHECK(finished == 3);  // the other threads finished their part before run() threw
        std::atomic<int> after{0};
        pool.run([&](int) { ++after; });
        CHECK(after == 4);
    }
    // several throwers: one of their exceptions arrives
    CHECK_THROWS_AS(pool.run([](int t) {
        if (t % 2) throw std::runtime_error("odd");
    }),
                    std::runtime_error);
}
