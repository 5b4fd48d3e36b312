#include "core/read_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "core/error.h"

namespace fsot {
namespace {

std::string quoted(const std::string& what, const std::string& path) {
    return what + " '" + path + "'";
}

// An open descriptor, closed on every path out.
struct Descriptor {
    int fd;
    ~Descriptor() {
        if (fd >= 0) ::close(fd);
    }
};

}  // namespace

std::uint64_t readable_file_size(const std::string& path, const std::string& what) {
    struct stat info {};
    if (::stat(path.c_str(), &info) != 0)
        throw Error("cannot read " + quoted(what, path) + ": " + std::strerror(errno));
    if (S_ISDIR(info.st_mode)) throw Error(quoted(what, path) + " is a folder, not a file");
    if (!S_ISREG(info.st_mode)) throw Error(quoted(what, path) + " is not a regular file");
    if (::access(path.c_str(), R_OK) != 0)
        throw Error("cannot read " + quoted(what, path) + ": " + std::strerror(errno));
    return static_cast<std::uint64_t>(info.st_size);
}

std::string read_text_file(const std::string& path, const std::string& what,
                           std::uint64_t max_bytes) {
    const std::uint64_t size = readable_file_size(path, what);
    if (size > max_bytes)
        throw Error(quoted(what, path) + " is " + std::to_string(size) + " bytes; the limit is " +
                    std::to_string(max_bytes));
    Descriptor d{::open(path.c_str(), O_RDONLY | O_CLOEXEC)};
    if (d.fd < 0) throw Error("cannot read " + quoted(what, path) + ": " + std::strerror(errno));
    std::string text;
    char buf[65536];
    for (;;) {
        ssize_t got = ::read(d.fd, buf, sizeof buf);
        if (got < 0) {
            if (errno == EINTR) continue;
            throw Error("cannot read " + quoted(what, path) + ": " + std::strerror(errno));
        }
        if (got == 0) break;
        text.append(buf, static_cast<std::size_t>(got));
        // the file may have grown since stat()
        if (text.size() > max_bytes)
            throw Error(quoted(what, path) + " is more than " + std::to_string(max_bytes) +
                        " bytes");
    }
    return text;
}

}  // namespace fsot
