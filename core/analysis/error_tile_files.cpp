#include "core/analysis/error_tile_files.h"

#include <cstdio>
#include <ostream>

#include "core/analysis/analysis_files.h"
#include "core/atomic_file.h"
#include "core/error.h"

namespace fsot {
namespace {

std::string join(const std::string& dir, const std::string& name) {
    return dir.empty() || dir.back() == '/' ? dir + name : dir + "/" + name;
}

std::string number(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    return buf;
}

}  // namespace

ErrorTileQuality average_error_tiles(const std::vector<ErrorTileQuality>& tiles) {
    if (tiles.empty()) throw Error("error tile: nothing to average");
    ErrorTileQuality out = tiles.front();
    const double n = static_cast<double>(tiles.size());
    auto mean = [&](double ErrorTileQuality::*field) {
        double s = 0;
        for (const auto& t : tiles) s += t.*field;
        return s / n;
    };
    auto family_mean = [&](ErrorTileFamily ErrorTileQuality::*family,
                           double ErrorTileFamily::*field) {
        double s = 0;
        for (const auto& t : tiles) s += (t.*family).*field;
        return s / n;
    };
    out.low_frequency_power = mean(&ErrorTileQuality::low_frequency_power);
    out.dc_power = mean(&ErrorTileQuality::dc_power);
    out.perceived_rms = mean(&ErrorTileQuality::perceived_rms);
    for (auto family : {&ErrorTileQuality::gaussian, &ErrorTileQuality::heaviside}) {
        (out.*family).low_frequency_power =
            family_mean(family, &ErrorTileFamily::low_frequency_power);
        (out.*family).dc_power = family_mean(family, &ErrorTileFamily::dc_power);
        (out.*family).perceived_rms = family_mean(family, &ErrorTileFamily::perceived_rms);
    }
    for (std::size_t k = 0; k < out.spectrum.size(); ++k) {
        double s = 0;
        for (const auto& t : tiles) s += t.spectrum[k];
        out.spectrum[k] = s / n;
    }
    return out;
}

PowerSpectrum error_tile_spectrum(const ErrorTileQuality& q) {
    const int T = q.tile, R = T / 2;
    PowerSpectrum s;
    s.radius = R;
    s.points = static_cast<std::size_t>(T) * T;
    s.power.resize(static_cast<std::size_t>(s.width()) * s.width());
    for (int ky = -R; ky <= R; ++ky)
        for (int kx = -R; kx <= R; ++kx) {
            const int x = ((kx % T) + T) % T, y = ((ky % T) + T) % T;
            s.power[(ky + R) * s.width() + (kx + R)] =
                q.spectrum[static_cast<std::size_t>(y) * T + x];
        }
    return s;
}

void write_error_tile_files(const std::string& dir, const ErrorTileQuality& q,
                            std::size_t realisations, double cutoff, const ToneMapOptions& tone,
                            const std::string& image_extension) {
    write_file_atomically(join(dir, "error_tile.csv"), [&](std::ostream& out) {
        out << "tile,spp,realisations,cutoff,low_frequency_power,gaussian_lfp,heaviside_lfp,"
               "dc_power,gaussian_dc,heaviside_dc,perceived_rms,gaussian_perceived_rms,heaviside_"
               "perceived_rms\n"
            << q.tile << ',' << q.spp << ',' << realisations << ',' << number(cutoff) << ','
            << number(q.low_frequency_power) << ',' << number(q.gaussian.low_frequency_power) << ','
            << number(q.heaviside.low_frequency_power) << ',' << number(q.dc_power) << ','
            << number(q.gaussian.dc_power) << ',' << number(q.heaviside.dc_power) << ','
            << number(q.perceived_rms) << ',' << number(q.gaussian.perceived_rms) << ','
            << number(q.heaviside.perceived_rms) << '\n';
    });
    const PowerSpectrum spectrum = error_tile_spectrum(q);
    if (!image_extension.empty())
        write_spectrum_image(join(dir, "error_spectrum." + image_extension), spectrum, tone);
    write_spectrum_floats(join(dir, "error_spectrum.f32"), spectrum);
    write_radial_csv(join(dir, "error_radial.csv"), radial_average(spectrum));
}

}  // namespace fsot
