#pragma once
#include <cstddef>
#include <string>

namespace fsot {

// The shown form of bytes from a file in a one-line message: control and non-ASCII bytes
// escaped as \xHH (a NUL inside a number must not end the line), cut after about
// `max_chars` characters with "...".
std::string printable(const std::string& bytes, std::size_t max_chars);

}  // namespace fsot
