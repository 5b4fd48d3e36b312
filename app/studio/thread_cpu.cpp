#include "app/studio/thread_cpu.h"

#include <unistd.h>

#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace fsot::studio {
namespace {

// "llvmpipe-1" -> "llvmpipe"; names without a numbered suffix stay as they are.
std::string group_of(std::string name) {
    const std::size_t dash = name.rfind('-');
    if (dash == std::string::npos || dash + 1 == name.size()) return name;
    for (std::size_t i = dash + 1; i < name.size(); ++i)
        if (!std::isdigit(static_cast<unsigned char>(name[i]))) return name;
    return name.substr(0, dash);
}

// schedstat's run and wait times (nanoseconds) where the kernel has it, else user + system
// time from stat (clock ticks) and no wait.
ThreadTimes times_of(const std::filesystem::path& task) {
    std::ifstream schedstat(task / "schedstat");
    double run_ns = 0, wait_ns = 0;
    if (schedstat >> run_ns >> wait_ns) return {run_ns * 1e-9, wait_ns * 1e-9};
    std::ifstream stat(task / "stat");
    std::string line;
    std::getline(stat, line);
    const std::size_t close = line.rfind(')');  // the name may hold spaces and parentheses
    if (close == std::string::npos) return {};
    std::istringstream fields(line.substr(close + 2));
    std::string field;
    double utime = 0, stime = 0;
    for (int i = 3; fields >> field; ++i) {  // field 3 is the state; 14 and 15 the times
        if (i == 14) utime = std::stod(field);
        if (i == 15) {
            stime = std::stod(field);
            break;
        }
    }
    return {(utime + stime) / 100.0, 0.0};  // USER_HZ is 100 on Linux
}

}  // namespace

ThreadTimesByName thread_times() {
    ThreadTimesByName times;
    std::error_code ec;
    for (const auto& task : std::filesystem::directory_iterator("/proc/self/task", ec)) {
        std::ifstream comm(task.path() / "comm");
        std::string name;
        if (!std::getline(comm, name)) continue;  // the thread has just ended
        if (task.path().filename() == std::to_string(getpid())) name = "main";
        const ThreadTimes t = times_of(task.path());
        ThreadTimes& sum = times[group_of(name)];
        sum.run += t.run;
        sum.wait += t.wait;
    }
    return times;
}

ThreadTimesByName thread_times_between(const ThreadTimesByName& before,
                                       const ThreadTimesByName& after) {
    ThreadTimesByName used;
    for (const auto& [name, t] : after) {
        auto was = before.find(name);
        const ThreadTimes from = was == before.end() ? ThreadTimes{} : was->second;
        used[name] = {t.run - from.run, t.wait - from.wait};
    }
    return used;
}

}  // namespace fsot::studio
