#include "app/studio/spectrum_image.h"

#include <algorithm>
#include <cmath>
#include <iomanip>

#include "core/atomic_file.h"

namespace fsot::studio {

std::vector<std::uint8_t> spectrum_rgba(const PowerSpectrum& s) {
    const int w = s.width();
    std::vector<std::uint8_t> rgba(std::size_t(w) * w * 4);
    for (int row = 0; row < w; ++row) {
        const int ky = s.radius - row;
        for (int col = 0; col < w; ++col) {
            const int kx = col - s.radius;
            double p = s.at(kx, ky);
            double v = std::clamp((std::log10(std::max(p, 1e-6)) + 2.0) / 3.0, 0.0, 1.0);
            auto g = std::uint8_t(std::lround(std::pow(v, 0.9) * 255));
            std::uint8_t* px = &rgba[(std::size_t(row) * w + col) * 4];
            px[0] = px[1] = px[2] = g;
            px[3] = 255;
        }
    }
    return rgba;
}

void write_radial_csv(const std::string& path, const RadialAverage& r) {
    write_file_atomically(path, [&](std::ostream& out) {
        out << "frequency,power,anisotropy_db\n" << std::setprecision(9);
        for (std::size_t i = 0; i < r.frequency.size(); ++i)
            out << r.frequency[i] << ',' << r.power[i] << ',' << (i < r.anisotropy_db.size() ? r.anisotropy_db[i] : 0.0)
                << '\n';
    });
}

}  // namespace fsot::studio
