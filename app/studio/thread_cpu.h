#pragma once
#include <map>
#include <string>

namespace fsot::studio {

// Seconds a thread has run on a CPU, and (where the kernel keeps scheduler statistics) has
// been ready to run but waited for one.
struct ThreadTimes {
    double run = 0, wait = 0;
};
using ThreadTimesByName = std::map<std::string, ThreadTimes>;

// The times of this process's live threads so far, summed by thread name, with a trailing
// "-N" dropped (Mesa's rasterizer threads "llvmpipe-0", "llvmpipe-1" count as "llvmpipe"),
// the main thread (the UI's) as "main".
// On a shared machine wall-clock frame times follow the load; CPU time per frame says what a
// frame costs: the UI thread ("main"), the driver's drawing threads, and the workers
// (name_this_thread); the wait says what the load took. Linux only (an empty map
// elsewhere); a thread that ended takes its time with it.
ThreadTimesByName thread_times();

// Per-name differences `after - before` (names only in `after` count from zero).
ThreadTimesByName thread_times_between(const ThreadTimesByName& before,
                                       const ThreadTimesByName& after);

}  // namespace fsot::studio
