#pragma once
#include <functional>
#include <ostream>
#include <string>

namespace fsot {

// Writes through a temporary file beside `path` and renames it into place, so a failure leaves
// no partial file behind. Throws an Error naming the file.
void write_file_atomically(const std::string& path, const std::function<void(std::ostream&)>& write,
                           bool binary = false);

}  // namespace fsot
