#include "app/studio/spectrum_image.h"

#include <algorithm>
#include <cmath>
#include <iomanip>

#include "core/analysis/spectrum_image.h"
#include "core/atomic_file.h"

namespace fsot::studio {

std::vector<std::uint8_t> spectrum_rgba(const PowerSpectrum& s) {
    const std::vector<float> grey = tone_map(s);
    std::vector<std::uint8_t> rgba(grey.size() * 4);
    for (std::size_t i = 0; i < grey.size(); ++i) {
        auto g = std::uint8_t(std::lround(std::clamp(grey[i], 0.0f, 1.0f) * 255.0f));
        rgba[4 * i] = rgba[4 * i + 1] = rgba[4 * i + 2] = g;
        rgba[4 * i + 3] = 255;
    }
    return rgba;
}

void write_radial_csv(const std::string& path, const RadialAverage& r) {
    write_file_atomically(path, [&](std::ostream& out) {
        out << "frequency,power,anisotropy_db\n" << std::setprecision(9);
        for (std::size_t i = 0; i < r.frequency.size(); ++i)
            out << r.frequency[i] << ',' << r.power[i] << ','
                << (i < r.anisotropy_db.size() ? r.anisotropy_db[i] : 0.0) << '\n';
    });
}

}  // namespace fsot::studio
