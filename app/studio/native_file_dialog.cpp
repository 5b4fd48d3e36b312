#include "app/studio/native_file_dialog.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <sstream>

#include "core/error.h"

extern char** environ;

namespace fsot::studio {
namespace {

bool on_path(const std::string& program) {
    const char* path = std::getenv("PATH");
    if (!path) return false;
    std::stringstream dirs(path);
    std::string dir;
    while (std::getline(dirs, dir, ':'))
        if (!dir.empty() && access((dir + "/" + program).c_str(), X_OK) == 0) return true;
    return false;
}

bool on_kde() {
    const char* desktop = std::getenv("XDG_CURRENT_DESKTOP");
    return desktop && std::strstr(desktop, "KDE");
}

// "Scenes (*.json *.JSON)" patterns for the filter of either tool.
std::string patterns(const ui::FileRequest& r) {
    std::string out;
    for (const std::string& e : r.extensions) out += (out.empty() ? "*" : " *") + e;
    return out;
}

}  // namespace

DialogTool find_dialog_tool(const std::string& mode) {
    if (mode == "builtin") return DialogTool::None;
    const bool zenity = on_path("zenity"), kdialog = on_path("kdialog");
    if (kdialog && (on_kde() || !zenity)) return DialogTool::Kdialog;
    if (zenity) return DialogTool::Zenity;
    return DialogTool::None;
}

const char* to_string(DialogTool tool) {
    switch (tool) {
    case DialogTool::Zenity: return "zenity";
    case DialogTool::Kdialog: return "kdialog";
    default: return "the studio's own";
    }
}

std::vector<std::string> dialog_command(DialogTool tool, const ui::FileRequest& r,
                                        const std::string& start) {
    const bool save = r.mode == ui::FileRequest::Mode::Save;
    const std::string filter = patterns(r);
    if (tool == DialogTool::Zenity) {
        std::vector<std::string> a = {"zenity", "--file-selection", "--title=" + r.title,
                                      "--filename=" + start};
        if (save) {
            a.push_back("--save");
            a.push_back("--confirm-overwrite");
        }
        if (!filter.empty()) {
            a.push_back("--file-filter=" + r.filter_label + " | " + filter);
            a.push_back("--file-filter=All files | *");
        }
        return a;
    }
    if (tool == DialogTool::Kdialog) {
        std::vector<std::string> a = {"kdialog", "--title", r.title,
                                      save ? "--getsavefilename" : "--getopenfilename", start};
        if (!filter.empty()) a.push_back(r.filter_label + " (" + filter + ")");
        return a;
    }
    return {};
}

NativeFileDialog::NativeFileDialog(const std::vector<std::string>& argv) {
    int pipe_fds[2];
    if (pipe(pipe_fds) != 0) throw Error(std::string("file dialog: ") + std::strerror(errno));
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, pipe_fds[1], STDOUT_FILENO);
    posix_spawn_file_actions_addclose(&actions, pipe_fds[0]);
    posix_spawn_file_actions_addclose(&actions, pipe_fds[1]);
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    const int failed = posix_spawnp(&pid_, args[0], &actions, nullptr, args.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    close(pipe_fds[1]);
    if (failed) {
        close(pipe_fds[0]);
        throw Error("cannot start " + argv[0] + ": " + std::strerror(failed));
    }
    out_ = pipe_fds[0];
    fcntl(out_, F_SETFL, fcntl(out_, F_GETFL) | O_NONBLOCK);
}

NativeFileDialog::~NativeFileDialog() {
    if (pid_ > 0) {
        kill(pid_, SIGTERM);
        waitpid(pid_, nullptr, 0);
    }
    if (out_ >= 0) close(out_);
}

std::optional<std::string> NativeFileDialog::poll() {
    char buf[4096];
    for (;;) {
        const ssize_t n = read(out_, buf, sizeof buf);
        if (n <= 0) break;
        output_.append(buf, std::size_t(n));
    }
    if (pid_ <= 0) return std::string();
    int status = 0;
    if (waitpid(pid_, &status, WNOHANG) != pid_) return std::nullopt;
    pid_ = -1;
    for (;;) {  // what it wrote just before it ended
        const ssize_t n = read(out_, buf, sizeof buf);
        if (n <= 0) break;
        output_.append(buf, std::size_t(n));
    }
    // Status 1 (or a signal) is a cancelled dialog.
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) return std::string();
    while (!output_.empty() && (output_.back() == '\n' || output_.back() == '\r'))
        output_.pop_back();
    return output_;
}

}  // namespace fsot::studio
