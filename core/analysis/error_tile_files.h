#pragma once
#include <string>
#include <vector>

#include "core/analysis/error_tile.h"
#include "core/analysis/power_spectrum.h"
#include "core/analysis/spectrum_image.h"

namespace fsot {

// The mean of several realisations' error-tile measures (scalars and spectra averaged).
ErrorTileQuality average_error_tiles(const std::vector<ErrorTileQuality>& tiles);

// The T x T FFT-order error spectrum as a centred PowerSpectrum of radius T / 2 (the Nyquist
// row and column, one frequency for even T, appear on both sides), points = T^2: radial
// averages then have frequency in cycles per pixel (0.5 = Nyquist).
PowerSpectrum error_tile_spectrum(const ErrorTileQuality& quality);

// Files `fsot analyze` writes for pixel scenes (docs/analysis.md "Error tiles"):
//   error_tile.csv         one row: tile, spp, realisations, cutoff, the nine measures
//   error_spectrum.EXT     tone-mapped error spectrum (EXT = image_extension; empty: none)
//   error_spectrum.f32     its float32 values, (T+1)^2 (even T), PowerSpectrum's order
//   error_radial.csv       frequency (cycles per pixel), power, anisotropy_db
void write_error_tile_files(const std::string& dir, const ErrorTileQuality& quality,
                            std::size_t realisations, double cutoff, const ToneMapOptions& tone,
                            const std::string& image_extension);

}  // namespace fsot
