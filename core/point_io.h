#pragma once
#include <cstdint>
#include <istream>
#include <ostream>
#include <string>

#include "point_set.h"
#include "scene.h"

namespace fsot {

// Point files, chosen by extension (docs/formats.md):
//   .txt  one point per line in index order, coordinates separated by spaces, 17 significant
//         digits (UTK's text format)
//   .csv  header `index,c,x,y,...` (pixel scenes: `index,pixel_x,pixel_y,sample,x,y,...`)
//   .npy  float64 array of shape (n, d), C order
//   .bin  raw little-endian float64, n x d, no header (the dimension comes from the scene)
enum class PointFormat { Text, Csv, Npy, Bin };

PointFormat point_format_from_path(const std::string& path);  // throws on an unknown extension

// Writes atomically (temporary file + rename). `scene` supplies the class coordinates for CSV.
void write_points(const std::string& path, const PointSet& points, const Scene& scene);
// The file's content alone, for callers that stage several outputs (core/atomic_file.h).
void write_points_to(std::ostream& out, PointFormat format, const PointSet& points,
                     const Scene& scene);

// Reads any format; `dim` is required for .bin and checked against the others when > 0.
// NaN, infinities and coordinates outside [0, 1] are errors naming the file and the line/point.
// Files must be regular and readable; at most kMaxDimension coordinates and 2^31 points; a .npy
// header (at most kMaxNpyHeaderBytes) must give a little-endian float64/float32 (n, d) array
// whose size matches the file's before anything is allocated for it.
PointSet read_points(const std::string& path, int dim = 0);

// The same from a stream of `size` bytes; `name` stands for the file in messages.
PointSet read_points_from(std::istream& in, std::uint64_t size, PointFormat format,
                          const std::string& name, int dim = 0);

inline constexpr std::uint64_t kMaxNpyHeaderBytes = 65536;

}  // namespace fsot
