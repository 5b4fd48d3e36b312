// libFuzzer target: the point-file readers (core/point_io.cpp). The first byte picks the format
// (low two bits: .txt, .csv, .npy, .bin) and the dimension the caller expects (next four bits,
// 0 to 8: 0 = any); the rest is the file. Any input must give points or an fsot::Error.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "core/error.h"
#include "core/point_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size < 1) return 0;
    static const fsot::PointFormat formats[] = {fsot::PointFormat::Text, fsot::PointFormat::Csv,
                                                fsot::PointFormat::Npy, fsot::PointFormat::Bin};
    const fsot::PointFormat format = formats[data[0] & 3];
    const int dim = ((data[0] >> 2) & 15) % 9;
    std::istringstream in(std::string(reinterpret_cast<const char*>(data + 1), size - 1));
    try {
        fsot::PointSet p = fsot::read_points_from(in, size - 1, format, "fuzz", dim);
        // what the readers promise: d coordinates per point, all finite and in [0, 1]
        if (p.dim < 1 || p.dim > 8 || p.coords.size() % p.dim != 0 || (dim > 0 && p.dim != dim))
            __builtin_trap();
        for (double x : p.coords)
            if (!(x >= 0 && x <= 1)) __builtin_trap();
    } catch (const fsot::Error&) {}
    return 0;
}
