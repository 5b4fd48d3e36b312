#include "core/atomic_file.h"

#include <cstdio>
#include <fstream>
#include <unistd.h>

#include "core/error.h"

namespace fsot {

void write_file_atomically(const std::string& path, const std::function<void(std::ostream&)>& write,
                           bool binary) {
    const std::string tmp = path + ".tmp" + std::to_string(::getpid());
    try {
        std::ofstream out(tmp, binary ? std::ios::binary : std::ios::out);
        if (!out) throw Error("cannot write '" + path + "'");
        write(out);
        out.flush();
        if (!out) throw Error("writing '" + path + "' failed");
    } catch (...) {
        std::remove(tmp.c_str());
        throw;
    }
    if (std::rename(tmp.c_str(), path.c_str()) != 0) {
        std::remove(tmp.c_str());
        throw Error("cannot write '" + path + "' (rename failed)");
    }
}

}  // namespace fsot
