#include "app/cli/bench_child.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <fstream>
#include <sstream>

extern char** environ;

namespace fsot::cli {
namespace {

std::string read_text(const std::string& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

std::string last_line(const std::string& text) {
    std::size_t end = text.find_last_not_of("\n");
    if (end == std::string::npos) return "";
    std::size_t begin = text.find_last_of('\n', end);
    return text.substr(begin == std::string::npos ? 0 : begin + 1,
                       end + 1 - (begin == std::string::npos ? 0 : begin + 1));
}

}  // namespace

ChildResult run_child(const std::vector<std::string>& args) {
    static int serial = 0;
    const std::string stem =
        "/tmp/fsot_bench_child_" + std::to_string(::getpid()) + "_" + std::to_string(serial++);
    const std::string out_path = stem + ".out", err_path = stem + ".err";
    std::vector<std::string> argv_text = {"/proc/self/exe"};
    argv_text.insert(argv_text.end(), args.begin(), args.end());
    argv_text.push_back("--child-out");
    argv_text.push_back(out_path);
    std::vector<char*> argv;
    for (std::string& a : argv_text) argv.push_back(a.data());
    argv.push_back(nullptr);

    // The child's stdout and stderr go to a file: its messages are shown only when it fails.
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 2, err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                     0600);
    posix_spawn_file_actions_adddup2(&actions, 2, 1);
    ChildResult result;
    pid_t pid = -1;
    const int rc = posix_spawn(&pid, "/proc/self/exe", &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (rc != 0) {
        result.last_error = "cannot start a child process";
        return result;
    }
    int status = 0;
    struct rusage usage {};
    while (::wait4(pid, &status, 0, &usage) < 0 && errno == EINTR) {}
    result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    result.max_rss_bytes = static_cast<std::size_t>(usage.ru_maxrss) * 1024;
    result.output = read_text(out_path);
    result.last_error = last_line(read_text(err_path));
    if (!WIFEXITED(status))
        result.last_error = "killed by signal " + std::to_string(WTERMSIG(status));
    std::remove(out_path.c_str());
    std::remove(err_path.c_str());
    return result;
}

}  // namespace fsot::cli
