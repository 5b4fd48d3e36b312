#include "core/printable.h"

#include <cstdio>

namespace fsot {

std::string printable(const std::string& bytes, std::size_t max_chars) {
    std::string s;
    for (char ch : bytes) {
        if (s.size() >= max_chars) return s + "...";
        const unsigned char u = static_cast<unsigned char>(ch);
        if (u < 0x20 || u >= 0x7f) {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\x%02x", u);
            s += buf;
        } else {
            s += ch;
        }
    }
    return s;
}

}  // namespace fsot
