// The part of a PNG check that needs zlib, built into the OpenImageIO module: the image data
// must inflate to exactly the scanlines that the header promises, each with a known filter type.
// libpng reports these faults by printing its own lines on stderr; checked here, a corrupt file
// gives one line of ours instead.
#include "core/oiio/png_data_check.h"

#include <zlib.h>

#include <algorithm>
#include <vector>

namespace fsot {

std::string png_data_problem(const unsigned char* data, const PngLayout& layout) {
    const std::vector<std::uint64_t> rows = layout.scanline_lengths();
    z_stream z{};
    if (inflateInit(&z) != Z_OK) return "cannot start zlib";
    std::vector<unsigned char> out(1 << 16);
    std::size_t row = 0;
    std::uint64_t left_in_row = rows.empty() ? 0 : rows[0];
    bool at_row_start = true, ended = false;
    std::string problem;
    for (const auto& [offset, length] : layout.image_data) {
        z.next_in = const_cast<unsigned char*>(data + offset);
        z.avail_in = static_cast<uInt>(length);
        while (z.avail_in > 0 && problem.empty() && !ended) {
            z.next_out = out.data();
            z.avail_out = static_cast<uInt>(out.size());
            const int rc = inflate(&z, Z_NO_FLUSH);
            if (rc != Z_OK && rc != Z_STREAM_END && rc != Z_BUF_ERROR) {
                problem =
                    std::string("bad compressed data (") + (z.msg ? z.msg : "zlib error") + ")";
                break;
            }
            const std::size_t got = out.size() - z.avail_out;
            for (std::size_t i = 0; i < got && problem.empty();) {
                if (row >= rows.size()) break;  // data past the last row: libpng ignores it too
                if (at_row_start) {
                    if (out[i] > 4)
                        problem = "unknown filter type " + std::to_string(out[i]) + " in row " +
                                  std::to_string(row);
                    at_row_start = false;
                }
                const std::uint64_t take = std::min<std::uint64_t>(left_in_row, got - i);
                i += static_cast<std::size_t>(take);
                left_in_row -= take;
                if (left_in_row == 0 && ++row < rows.size()) {
                    left_in_row = rows[row];
                    at_row_start = true;
                }
            }
            if (rc == Z_STREAM_END) ended = true;
            if (rc == Z_BUF_ERROR && got == 0) break;  // needs the next chunk's input
        }
        if (!problem.empty() || ended) break;
    }
    inflateEnd(&z);
    if (!problem.empty()) return problem;
    if (!ended || row < rows.size()) return "not enough image data (truncated or corrupt)";
    return "";
}

}  // namespace fsot
