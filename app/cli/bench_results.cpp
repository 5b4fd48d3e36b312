#include "app/cli/bench_results.h"

#include <cmath>
#include <limits>

namespace fsot::cli {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double parse_number(const std::map<std::string, std::string>& m, const std::string& key) {
    auto it = m.find(key);
    if (it == m.end()) return kNaN;
    try {
        return std::stod(it->second);
    } catch (...) { return kNaN; }
}

}  // namespace

double CaseResult::number(const std::string& key) const { return parse_number(run, key); }

std::string CaseResult::text(const std::string& key) const {
    auto it = run.find(key);
    return it == run.end() ? "" : it->second;
}

std::vector<Checkpoint> CaseResult::headline_curve() const {
    std::vector<Checkpoint> out;
    const std::string measure = text("headline");
    for (const CurvePoint& p : curve) {
        if (p.measure != measure) continue;
        if (out.empty() || out.back().iteration != p.iteration)
            out.push_back({p.iteration, p.seconds, kNaN});
        Checkpoint& c = out.back();
        if (std::isfinite(p.value) && (std::isnan(c.headline) || p.value > c.headline))
            c.headline = p.value;
    }
    return out;
}

double CaseResult::seconds_to(double quality) const {
    for (const Checkpoint& c : headline_curve())
        if (c.headline <= quality) return c.seconds;
    return kNaN;
}

double CaseResult::best_headline() const {
    double best = kNaN;
    for (const Checkpoint& c : headline_curve())
        if (std::isfinite(c.headline) && (std::isnan(best) || c.headline < best)) best = c.headline;
    return best;
}

double SweepResult::number(const std::string& key) const { return parse_number(values, key); }

double SweepResult::working_bytes() const {
    return number("peak_rss_bytes") - number("rss_before_bytes");
}

}  // namespace fsot::cli
