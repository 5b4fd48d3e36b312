#pragma once
#include <cstdint>
#include <string>

namespace fsot {

// Input files, checked before anything is read: the size of `path` if it is a regular file that
// can be opened; otherwise an Error in people's words naming `what` and the file ("cannot read
// scene file 'a.json': No such file or directory", "point file 'out' is a folder").
std::uint64_t readable_file_size(const std::string& path, const std::string& what);

// The whole file, refused before reading when it is larger than `max_bytes`.
std::string read_text_file(const std::string& path, const std::string& what,
                           std::uint64_t max_bytes);

}  // namespace fsot
