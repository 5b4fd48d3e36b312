#include "app/cli/bench_machine.h"

#include <malloc.h>
#include <sys/resource.h>

#include <ctime>
#include <fstream>
#include <thread>

#include "app/backend/backend.h"

namespace fsot::cli {
namespace {

// A "Vm...:  1234 kB" line of /proc/self/status, in bytes (0 when absent).
std::size_t status_kb(const char* key) {
    std::ifstream in("/proc/self/status");
    std::string line;
    const std::string prefix = std::string(key) + ":";
    while (std::getline(in, line))
        if (line.rfind(prefix, 0) == 0) return std::stoull(line.substr(prefix.size())) * 1024;
    return 0;
}

}  // namespace

std::string load_average() {
    std::ifstream in("/proc/loadavg");
    std::string a, b, c;
    if (!(in >> a >> b >> c)) return "unknown";
    return a + " " + b + " " + c;
}

Machine describe_machine() {
    Machine m;
    std::ifstream in("/proc/cpuinfo");
    std::string line;
    while (std::getline(in, line))
        if (line.rfind("model name", 0) == 0) {
            m.cpu = line.substr(line.find(':') + 2);
            break;
        }
    if (m.cpu.empty()) m.cpu = "unknown CPU";
    m.hardware_threads = static_cast<int>(std::thread::hardware_concurrency());
    std::string name;
    if (cuda_available(&name)) m.gpu = name;
    m.load_average = load_average();
    char buf[32];
    const std::time_t now = std::time(nullptr);
    std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
    m.date = buf;
    return m;
}

double process_cpu_seconds() {
    struct rusage u {};
    getrusage(RUSAGE_SELF, &u);
    return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
           1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

std::size_t resident_bytes() { return status_kb("VmRSS"); }
std::size_t peak_resident_bytes() { return status_kb("VmHWM"); }

bool reset_peak_resident() {
    std::ofstream out("/proc/self/clear_refs");
    out << "5";
    out.flush();
    return static_cast<bool>(out);
}

void release_free_memory() { malloc_trim(0); }

void map_large_allocations() { mallopt(M_MMAP_THRESHOLD, 1 << 20); }

}  // namespace fsot::cli
