#pragma once
#include <string>
#include <vector>

#include "core/analysis/spectrum_image.h"
#include "core/analysis/subset_analysis.h"

namespace fsot {

// The files `fsot analyze` writes into a folder (docs/analysis.md), each atomically:
//   LABEL_spectrum.EXT   tone-mapped spectrum, DC at the centre; EXT = image_extension
//                        ("png" or "pgm"; empty: no image)
//   LABEL_spectrum.f32   raw float32 spectrum (see write_spectrum_floats)
//   LABEL_radial.csv     frequency (units of sqrt(m), UTK), power, anisotropy_db (PSA)
// (none of them for 1D point sets, which have no 2D spectrum).
void write_subset_files(const std::string& dir, const SubsetAnalysis& analysis,
                        const ToneMapOptions& tone, const std::string& image_extension);

// A radial average as CSV, atomically: a header line "frequency,power,anisotropy_db", then one
// ring a row, 6 significant digits, NaN as "nan". `fsot analyze` (spectra and error tiles) and
// the studio's spectrum export write it.
void write_radial_csv(const std::string& path, const RadialAverage& radial);

// summary.csv (one row per subset, NaN as "nan") and summary.md (the same table, "n/a", with
// the conventions spelt out). `title` heads the Markdown file (scene and point files); `notes`
// are lines added below the table (measures of the whole scene).
void write_summary(const std::string& dir, const std::vector<SubsetSummary>& rows,
                   const std::string& title, const std::vector<std::string>& notes = {});

// progressive_error.csv: points, gaussian_mse, heaviside_mse at progressive_sample_sizes(m).
void write_progressive_csv(const std::string& dir, const ProgressiveError& curve);

// Every prefix size up to 64, then 16 per octave, and m itself: fine enough to show the dips of
// Fig. 15 without writing m rows.
std::vector<std::size_t> progressive_sample_sizes(std::size_t m);

}  // namespace fsot
