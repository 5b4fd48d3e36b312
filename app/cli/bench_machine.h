#pragma once
// What `fsot bench` records of the machine and of a run's memory.
#include <cstddef>
#include <string>

namespace fsot::cli {

struct Machine {
    std::string cpu;  // model name from /proc/cpuinfo
    int hardware_threads = 0;
    std::string gpu;           // "" when no CUDA device is usable (or the build has no CUDA)
    std::string load_average;  // the 1, 5 and 15 minute load averages, "2.41 2.10 1.90"
    std::string date;          // UTC, ISO 8601
};
Machine describe_machine();
std::string load_average();

// CPU seconds (user and system, all threads) this process has used: on a shared machine a
// measure of the work that other jobs' load inflates less than wall time.
double process_cpu_seconds();

// Resident memory of this process now (VmRSS) and its peak since the last reset (VmHWM), bytes.
std::size_t resident_bytes();
std::size_t peak_resident_bytes();
// Resets the peak to the current resident size (Linux /proc/self/clear_refs); false when the
// kernel does not allow it (the peak then stays the process's lifetime peak).
bool reset_peak_resident();
// Gives freed heap memory back to the system, so that it is not counted as resident.
void release_free_memory();
// Has every allocation of 1 MiB or more mapped on its own (glibc's threshold otherwise rises with
// the sizes freed, and large arrays then land in the heap, where the holes they leave stay
// resident): peaks then measure the arrays alive, not the allocation history.
void map_large_allocations();

}  // namespace fsot::cli
