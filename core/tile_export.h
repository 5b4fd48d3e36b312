#pragma once
#include <optional>
#include <string>

#include "core/point_set.h"
#include "core/scene.h"

namespace fsot {

// Error tiles (pixel-coordinate scenes) in the forms renderers take, by extension
// (docs/formats.md "Error tiles"):
//   .h / .hpp  a C++ header: the tile as doubles at 17 significant digits (the points bit for
//              bit) and sample(pixel_i, pixel_j, sample_index, dimension), pixels wrapping
//   .tile      raw binary: a 24-byte header ("FSOTTILE", version, T, spp, d as little-endian
//              uint32) and T * T * spp * d little-endian float64 values
//   .exr       an OpenEXR float32 texture, T * spp wide and T high, one channel per dimension
//              (OpenImageIO builds only)
// Value order everywhere: ((j * T + i) * spp + s) * d + k for sample s of pixel (i, j), column
// i, row j: the point order of pixel scenes.
enum class TileFormat { Header, Binary, Exr };

std::optional<TileFormat> tile_format_from_path(const std::string& path);

// Throws an Error before any work when the scene cannot be written as a tile (not pixel
// coordinates) or the format is not available in this build (.exr without OpenImageIO).
void check_tile_output(const std::string& path, const Scene& scene);

// Writes atomically; the header's namespace is the file's stem made an identifier.
void write_tile(const std::string& path, const PointSet& points, const Scene& scene);
// The file's content alone, for callers that stage several outputs (core/atomic_file.h); `path`
// names the header's namespace. EXR is encoded through a temporary file (OpenImageIO writes
// files), whose bytes are then copied to `out`.
void write_tile_to(std::ostream& out, TileFormat format, const PointSet& points, const Scene& scene,
                   const std::string& path);

struct TileFile {
    int tile = 0, spp = 0, dim = 0;
    PointSet points;  // in point order
};

// Reads a .tile file, checking the magic, version, sizes and values (NaN or outside [0, 1]).
TileFile read_tile_binary(const std::string& path);

}  // namespace fsot
