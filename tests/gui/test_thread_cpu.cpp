#include <atomic>
#include <chrono>
#include <thread>

#include "app/studio/thread_cpu.h"
#include "app/studio/thread_priority.h"
#include "tests/catch.h"

using namespace fsot::studio;

#if defined(__linux__)
TEST_CASE("thread times are summed by name: numbered threads as one and the main thread as main") {
    const ThreadTimesByName before = thread_times();
    std::atomic<bool> stop{false};
    // Two threads named like a driver's pool ("name-0", "name-1") that use the CPU.
    auto spin = [&](const char* name) {
        name_this_thread(name);
        volatile double x = 0;
        while (!stop) x = x + 1;
    };
    std::thread a(spin, "fsot-probe-0"), b(spin, "fsot-probe-1");
    const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(300);
    volatile double y = 0;
    while (std::chrono::steady_clock::now() < until) y = y + 1;  // the main thread too
    const ThreadTimesByName during = thread_times_between(before, thread_times());
    stop = true;
    a.join();
    b.join();
    REQUIRE(during.count("fsot-probe") == 1);
    CHECK(during.count("fsot-probe-0") == 0);
    CHECK(during.at("fsot-probe").run > 0.01);
    REQUIRE(during.count("main") == 1);
    CHECK(during.at("main").run > 0.01);
    CHECK(during.at("main").run < 0.31 + 0.05);  // no more than it was given, give or take
    CHECK(during.at("main").wait >= 0);
}
#endif
