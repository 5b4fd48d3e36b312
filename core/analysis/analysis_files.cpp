#include "core/analysis/analysis_files.h"

#include <cmath>
#include <cstdio>
#include <iterator>
#include <ostream>

#include "core/atomic_file.h"

namespace fsot {
namespace {

std::string number(double v) {
    if (std::isnan(v)) return "nan";
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    return buf;
}

std::string markdown_number(double v) { return std::isnan(v) ? "n/a" : number(v); }

std::string join(const std::string& dir, const std::string& name) {
    return dir.empty() || dir.back() == '/' ? dir + name : dir + "/" + name;
}

struct Column {
    const char* name;
    double SubsetSummary::*field;
};

constexpr Column kMeasureColumns[] = {
    {"low_frequency_power", &SubsetSummary::low_frequency_power},
    {"spectral_peak", &SubsetSummary::spectral_peak},
    {"face_rows", &SubsetSummary::face_rows},
    {"nn_min", &SubsetSummary::nn_min},
    {"nn_mean", &SubsetSummary::nn_mean},
    {"sw2", &SubsetSummary::sw2},
    {"wraparound_l2", &SubsetSummary::wraparound_l2},
    {"centred_l2", &SubsetSummary::centred_l2},
    {"gaussian_mse", &SubsetSummary::gaussian_mse},
    {"heaviside_mse", &SubsetSummary::heaviside_mse},
};

void write_csv(std::ostream& out, const std::vector<SubsetSummary>& rows) {
    out << "subset,points,realisations,radius";
    for (const Column& c : kMeasureColumns) out << ',' << c.name;
    out << '\n';
    for (const SubsetSummary& s : rows) {
        out << s.label << ',' << s.points << ',' << s.realisations << ',' << s.radius;
        for (const Column& c : kMeasureColumns) out << ',' << number(s.*c.field);
        out << '\n';
    }
}

void write_markdown(std::ostream& out, const std::vector<SubsetSummary>& rows,
                    const std::string& title, const std::vector<std::string>& notes) {
    out << "# " << title << "\n\n"
        << "| subset | points | realisations | radius |";
    for (const Column& c : kMeasureColumns) out << ' ' << c.name << " |";
    out << "\n|---|---:|---:|---:|";
    for (std::size_t k = 0; k < std::size(kMeasureColumns); ++k) out << "---:|";
    out << '\n';
    for (const SubsetSummary& s : rows) {
        out << "| " << s.label << " | " << s.points << " | " << s.realisations << " | " << s.radius
            << " |";
        for (const Column& c : kMeasureColumns) out << ' ' << markdown_number(s.*c.field) << " |";
        out << '\n';
    }
    if (!notes.empty()) out << '\n';
    for (const std::string& line : notes) out << line << '\n';
    out << "\n- low_frequency_power: mean over rings of the averaged P(k), 0 < |k| < 0.5 sqrt(m)"
           " (white noise 1)\n"
        << "- spectral_peak: max over |k| >= 0.5 sqrt(m), off the axes, of P(k) / mean P of its"
           " ring (irregular sets about 11 to 16, lattices 25 and more)\n"
        << "- face_rows: max over row periods 0.7 to 1.4 spacings of the periodogram of the"
           " distances to the nearest face, 1 to 4 spacings in (irregular about 1 to 4; rows"
           " tens and more; bounded scenes, uniform targets)\n"
        << "- nn_min, nn_mean: nearest-neighbour distance / sqrt(2 / (sqrt(3) m)) (hexagonal"
           " packing 1; toroidal when the scene is)\n"
        << "- sw2: sliced Wasserstein-2 distance to the uniform target, probability measures\n"
        << "- wraparound_l2, centred_l2: Hickernell's L2 discrepancies\n"
        << "- gaussian_mse, heaviside_mse: Monte-Carlo integration MSE over random integrands\n"
        << "- radial averages: frequency in units of sqrt(m) (UTK; PSA's axis is twice this),"
           " anisotropy in dB (PSA)\n";
}

}  // namespace

void write_subset_files(const std::string& dir, const SubsetAnalysis& analysis,
                        const ToneMapOptions& tone, const std::string& image_extension) {
    const std::string base = join(dir, analysis.summary.label);
    if (analysis.spectrum.power.empty()) return;  // 1D sets have no 2D spectrum
    if (!image_extension.empty())
        write_spectrum_image(base + "_spectrum." + image_extension, analysis.spectrum, tone);
    write_spectrum_floats(base + "_spectrum.f32", analysis.spectrum);
    write_radial_csv(base + "_radial.csv", analysis.radial);
}

void write_radial_csv(const std::string& path, const RadialAverage& r) {
    write_file_atomically(path, [&](std::ostream& out) {
        out << "frequency,power,anisotropy_db\n";
        for (std::size_t k = 0; k < r.frequency.size(); ++k)
            out << number(r.frequency[k]) << ',' << number(r.power[k]) << ','
                << number(k < r.anisotropy_db.size() ? r.anisotropy_db[k] : std::nan("")) << '\n';
    });
}

void write_summary(const std::string& dir, const std::vector<SubsetSummary>& rows,
                   const std::string& title, const std::vector<std::string>& notes) {
    write_file_atomically(join(dir, "summary.csv"),
                          [&](std::ostream& out) { write_csv(out, rows); });
    write_file_atomically(join(dir, "summary.md"),
                          [&](std::ostream& out) { write_markdown(out, rows, title, notes); });
}

void write_progressive_csv(const std::string& dir, const ProgressiveError& curve) {
    write_file_atomically(join(dir, "progressive_error.csv"), [&](std::ostream& out) {
        out << "points,gaussian_mse,heaviside_mse\n";
        for (std::size_t k : progressive_sample_sizes(curve.gaussian_mse.size()))
            out << k << ',' << number(curve.gaussian_mse[k - 1]) << ','
                << number(curve.heaviside_mse[k - 1]) << '\n';
    });
}

std::vector<std::size_t> progressive_sample_sizes(std::size_t m) {
    std::vector<std::size_t> sizes;
    for (std::size_t k = 1; k <= m && k <= 64; ++k) sizes.push_back(k);
    for (double octave = 6 + 1.0 / 16;; octave += 1.0 / 16) {
        const auto k = static_cast<std::size_t>(std::lround(std::exp2(octave)));
        if (k >= m) break;
        if (k > sizes.back()) sizes.push_back(k);
    }
    if (sizes.empty() || sizes.back() != m) sizes.push_back(m);
    return sizes;
}

}  // namespace fsot
