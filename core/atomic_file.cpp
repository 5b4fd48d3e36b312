#include "core/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <mutex>

#include "core/error.h"

namespace fsot {
namespace {

// --- Temporary files removed when a signal ends the process ---------------------------------
// The handler may run at any instruction, so the list is fixed-size and lock-free, and the
// handler does only async-signal-safe work (unlink, sigaction, raise).
constexpr int kTempSlots = 32;
constexpr std::size_t kTempPathMax = 4096;
enum SlotState : int { Free = 0, Filling = 1, Ready = 2 };
struct TempSlot {
    std::atomic<int> state{Free};
    char path[kTempPathMax];
};
TempSlot g_slots[kTempSlots];

constexpr int kSignals[] = {SIGINT, SIGTERM, SIGHUP};
struct sigaction g_previous[3];

void remove_temporaries(int sig, siginfo_t* info, void* context) {
    for (TempSlot& s : g_slots)
        if (s.state.load() == Ready) ::unlink(s.path);
    for (int k = 0; k < 3; ++k) {
        if (kSignals[k] != sig) continue;
        const struct sigaction& old = g_previous[k];
        if (old.sa_flags & SA_SIGINFO) {
            if (old.sa_sigaction) old.sa_sigaction(sig, info, context);
        } else if (old.sa_handler == SIG_DFL) {
            // end the process as the signal would have: delivered again once this handler returns
            ::sigaction(sig, &old, nullptr);
            ::raise(sig);
        } else if (old.sa_handler != SIG_IGN) {
            old.sa_handler(sig);
        }
    }
}

// Puts the handler in front of whatever handles the signals now. Called for every temporary
// file rather than once, because programs (and test frameworks) install handlers of their own
// later; the one found is called after the temporary files are gone.
void install_signal_cleanup() {
    static std::mutex mutex;
    std::lock_guard<std::mutex> lock(mutex);
    for (int k = 0; k < 3; ++k) {
        struct sigaction now {};
        ::sigaction(kSignals[k], nullptr, &now);
        if ((now.sa_flags & SA_SIGINFO) && now.sa_sigaction == remove_temporaries)
            continue;  // ours already
        if (!(now.sa_flags & SA_SIGINFO) && now.sa_handler == SIG_IGN)
            continue;  // ignored (nohup): stays so
        g_previous[k] = now;
        struct sigaction ours {};
        ours.sa_sigaction = remove_temporaries;
        ours.sa_flags = SA_SIGINFO | SA_RESTART;
        sigemptyset(&ours.sa_mask);
        ::sigaction(kSignals[k], &ours, nullptr);
    }
}

// A slot for `path`, or -1 (too many at once, or too long a name: then only the normal paths
// out remove it).
int register_temporary(const std::string& path) {
    install_signal_cleanup();
    if (path.size() >= kTempPathMax) return -1;
    for (int k = 0; k < kTempSlots; ++k) {
        int expected = Free;
        if (!g_slots[k].state.compare_exchange_strong(expected, Filling)) continue;
        std::memcpy(g_slots[k].path, path.c_str(), path.size() + 1);
        g_slots[k].state.store(Ready);
        return k;
    }
    return -1;
}

void release_temporary(int slot) {
    if (slot >= 0) g_slots[slot].state.store(Free);
}

std::string folder_of(const std::string& path) {
    auto slash = path.find_last_of('/');
    if (slash == std::string::npos) return ".";
    return slash == 0 ? "/" : path.substr(0, slash);
}

std::string reason() { return std::strerror(errno); }

}  // namespace

std::string resolve_output_path(const std::string& path) {
    std::string at = path;
    for (int hop = 0; hop < 40; ++hop) {
        struct stat info {};
        if (::lstat(at.c_str(), &info) != 0 || !S_ISLNK(info.st_mode)) return at;
        std::string target(4096, '\0');
        ssize_t n = ::readlink(at.c_str(), &target[0], target.size());
        if (n <= 0 || std::size_t(n) >= target.size()) return at;
        target.resize(static_cast<std::size_t>(n));
        at = target[0] == '/' ? target : folder_of(at) + "/" + target;
    }
    return at;  // a loop of links: opening it will say so
}

void check_output_path(const std::string& path, const std::string& option) {
    const std::string where = option + " " + path;
    if (path.empty()) throw Error(option + ": empty path");
    const std::string target = resolve_output_path(path);
    struct stat info {};
    if (::stat(target.c_str(), &info) == 0) {
        if (S_ISDIR(info.st_mode)) throw Error(where + ": is a folder");
        if (!S_ISREG(info.st_mode))
            throw Error(where + ": is not a regular file (fsot replaces the files it writes)");
    } else if (errno != ENOENT) {
        throw Error(where + ": " + reason());
    }
    const std::string folder = folder_of(target);
    if (::stat(folder.c_str(), &info) != 0)
        throw Error(where + ": cannot write in '" + folder + "': " + reason());
    if (!S_ISDIR(info.st_mode)) throw Error(where + ": '" + folder + "' is not a folder");
    // The one sure test of permissions, read-only file systems, quotas on inodes, ...: make a file.
    static std::atomic<unsigned> probes{0};
    const std::string probe =
        folder + "/.fsot-probe-" + std::to_string(::getpid()) + "-" + std::to_string(probes++);
    const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
    if (fd < 0) throw Error(where + ": cannot write in '" + folder + "': " + reason());
    ::close(fd);
    ::unlink(probe.c_str());
}

bool same_output_file(const std::string& a, const std::string& b) {
    const std::string ra = resolve_output_path(a), rb = resolve_output_path(b);
    struct stat sa {
    }, sb{};
    if (::stat(ra.c_str(), &sa) == 0 && ::stat(rb.c_str(), &sb) == 0)
        return sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
    std::error_code ea, eb;
    // absolute first: weakly_canonical leaves a relative path whose first part does not exist
    // relative ("x.txt" and "./x.txt" would differ)
    const auto ca = std::filesystem::weakly_canonical(std::filesystem::absolute(ra, ea), ea),
               cb = std::filesystem::weakly_canonical(std::filesystem::absolute(rb, eb), eb);
    return ea || eb ? ra == rb : ca == cb;
}

StagedFile::StagedFile(const std::string& path, const std::function<void(std::ostream&)>& write,
                       bool binary)
    : path_(path), target_(resolve_output_path(path)) {
    static std::atomic<unsigned> counter{0};
    temp_ = target_ + ".tmp" + std::to_string(::getpid()) + "." + std::to_string(counter++);
    // 0666 less the umask, as a plain new file would get; an existing target keeps its mode
    const int fd = ::open(temp_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0) throw Error("cannot write '" + path_ + "': " + reason());
    slot_ = register_temporary(temp_);
    struct stat info {};
    if (::stat(target_.c_str(), &info) == 0 && S_ISREG(info.st_mode))
        (void)::fchmod(fd, info.st_mode & 07777);
    ::close(fd);
    try {
        std::ofstream out(
            temp_, binary ? std::ios::binary | std::ios::trunc : std::ios::out | std::ios::trunc);
        if (!out) throw Error("cannot write '" + path_ + "': " + reason());
        errno = 0;
        write(out);
        out.close();
        if (!out)
            throw Error("writing '" + path_ + "' failed" +
                        (errno ? ": " + reason() : std::string()));
    } catch (...) {
        ::unlink(temp_.c_str());
        release_temporary(slot_);
        temp_.clear();
        throw;
    }
}

void StagedFile::commit() {
    if (committed_ || temp_.empty()) return;
    if (std::rename(temp_.c_str(), target_.c_str()) != 0) {
        const std::string why = reason();
        ::unlink(temp_.c_str());
        release_temporary(slot_);
        temp_.clear();
        throw Error("cannot write '" + path_ + "': " + why);
    }
    release_temporary(slot_);
    committed_ = true;
}

StagedFile::~StagedFile() {
    if (committed_ || temp_.empty()) return;
    ::unlink(temp_.c_str());
    release_temporary(slot_);
}

StagedPath::StagedPath(const std::string& path) : path_(path), target_(resolve_output_path(path)) {
    static std::atomic<unsigned> counter{0};
    const auto slash = target_.find_last_of('/');
    const auto dot = target_.find_last_of('.');
    const bool has_ext =
        dot != std::string::npos && (slash == std::string::npos || dot > slash + 1);
    const std::string stem = has_ext ? target_.substr(0, dot) : target_;
    const std::string ext = has_ext ? target_.substr(dot) : std::string();
    temp_ = stem + ".tmp" + std::to_string(::getpid()) + "." + std::to_string(counter++) + ext;
    slot_ = register_temporary(temp_);
}

std::string StagedPath::named(std::string message) const {
    for (std::size_t at = message.find(temp_); at != std::string::npos;
         at = message.find(temp_, at + path_.size()))
        message.replace(at, temp_.size(), path_);
    return message;
}

void StagedPath::commit() {
    if (committed_) return;
    struct stat info {};
    if (::stat(temp_.c_str(), &info) != 0)
        throw Error("cannot write '" + path_ + "': the writer made no file");
    // an existing file keeps its permissions, as StagedFile's do
    struct stat old {};
    if (::stat(target_.c_str(), &old) == 0 && S_ISREG(old.st_mode))
        (void)::chmod(temp_.c_str(), old.st_mode & 07777);
    if (std::rename(temp_.c_str(), target_.c_str()) != 0) {
        const std::string why = reason();
        ::unlink(temp_.c_str());
        release_temporary(slot_);
        slot_ = -1;
        throw Error("cannot write '" + path_ + "': " + why);
    }
    release_temporary(slot_);
    slot_ = -1;
    committed_ = true;
}

StagedPath::~StagedPath() {
    if (committed_) return;
    ::unlink(temp_.c_str());
    release_temporary(slot_);
}

void write_file_atomically(const std::string& path, const std::function<void(std::ostream&)>& write,
                           bool binary) {
    StagedFile file(path, write, binary);
    file.commit();
}

}  // namespace fsot
