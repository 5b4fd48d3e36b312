#include "core/analysis/subset.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <set>

#include "core/class_members.h"
#include "core/error.h"

namespace fsot {
namespace {

// Keeps letters, digits, '-' and '_' so that a label can be a file name.
std::string file_safe(const std::string& name) {
    std::string out;
    for (char ch : name) {
        bool keep = std::isalnum(static_cast<unsigned char>(ch)) || ch == '-' || ch == '_';
        out += keep ? ch : '_';
    }
    return out;
}

std::string number_text(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}

void check_class(const Scene& scene, const SubsetSpec& s) {
    if (s.class_index < 0 || s.class_index >= static_cast<int>(scene.classes.size()))
        throw Error("subset " + s.label() + ": class index " + std::to_string(s.class_index) +
                    " out of range (the scene has " + std::to_string(scene.classes.size()) +
                    " classes)");
    if (!(s.threshold >= 0 && s.threshold < 1))
        throw Error("subset " + s.label() + ": threshold z must be in [0, 1)");
}

// The optimizer's own member lists (core/class_members.h), so that analysis and optimisation
// agree on every subclass, pixel kernels wider than the tile included; pixel classes take the
// instance of pixel (0, 0).
std::vector<std::size_t> select_subclass(const Scene& scene, const SubsetSpec& s) {
    check_class(scene, s);
    const ClassMembers members = build_class_members(scene, scene.classes[s.class_index]);
    std::vector<std::uint32_t> scratch;
    const KeptSet kept = kept_set(members, scene.points, s.threshold, 0, scratch);
    std::vector<std::size_t> out(kept.size);
    for (std::size_t r = 0; r < kept.size; ++r) out[r] = kept.point(r);
    std::sort(out.begin(), out.end());
    return out;
}

std::vector<std::size_t> index_sequence(std::size_t begin, std::size_t end) {
    std::vector<std::size_t> out(end - begin);
    for (std::size_t i = begin; i < end; ++i) out[i - begin] = i;
    return out;
}

std::size_t parse_count(const std::string& text, const std::string& what) {
    char* end = nullptr;
    unsigned long long v = std::strtoull(text.c_str(), &end, 10);
    if (text.empty() || *end != '\0' || text[0] == '-')
        throw Error(what + ": '" + text + "' is not a non-negative integer");
    return static_cast<std::size_t>(v);
}

// Thresholds worth looking at for one index-coordinate class (see default_subsets).
std::vector<double> default_thresholds(const Scene& scene, const ClassFunction& w) {
    constexpr std::size_t kMaxLevels = 8;
    std::set<double> levels;
    for (std::size_t i = 0; i < scene.points.count && levels.size() <= kMaxLevels; ++i) {
        double v = w(scene.index_coordinate(i));
        if (v > 0) levels.insert(v);
    }
    if (levels.size() > kMaxLevels) return {0.0, 0.5};
    std::vector<double> z = {0.0};
    for (double v : levels)
        if (v < 1) z.push_back(v);
    return z;
}

}  // namespace

std::string SubsetSpec::label() const {
    switch (kind) {
    case Kind::All: return "all";
    case Kind::Subclass: {
        std::string name = class_name.empty() ? "" : "_" + file_safe(class_name);
        return "class" + std::to_string(class_index) + name + "_z" + number_text(threshold);
    }
    case Kind::IndexRange: return "range_" + std::to_string(begin) + "_" + std::to_string(end);
    case Kind::Prefix: return "prefix_" + std::to_string(end);
    }
    return "?";
}

SubsetSpec SubsetSpec::all() { return {}; }

SubsetSpec SubsetSpec::subclass(const Scene& scene, int class_index, double threshold) {
    SubsetSpec s;
    s.kind = Kind::Subclass;
    s.class_index = class_index;
    s.threshold = threshold;
    if (class_index >= 0 && class_index < static_cast<int>(scene.classes.size()))
        s.class_name = scene.classes[class_index].name;
    return s;
}

SubsetSpec SubsetSpec::index_range(std::size_t begin, std::size_t end) {
    SubsetSpec s;
    s.kind = Kind::IndexRange;
    s.begin = begin;
    s.end = end;
    return s;
}

SubsetSpec SubsetSpec::prefix(std::size_t k) {
    SubsetSpec s;
    s.kind = Kind::Prefix;
    s.end = k;
    return s;
}

std::vector<std::size_t> select_subset(const Scene& scene, const SubsetSpec& subset) {
    const std::size_t n = scene.points.count;
    switch (subset.kind) {
    case SubsetSpec::Kind::All: return index_sequence(0, n);
    case SubsetSpec::Kind::Subclass: return select_subclass(scene, subset);
    case SubsetSpec::Kind::IndexRange:
        if (!(subset.begin < subset.end && subset.end <= n))
            throw Error("subset " + subset.label() + ": needs begin < end <= " + std::to_string(n));
        return index_sequence(subset.begin, subset.end);
    case SubsetSpec::Kind::Prefix:
        if (!(subset.end >= 1 && subset.end <= n))
            throw Error("subset " + subset.label() + ": prefix size must be 1 to " +
                        std::to_string(n));
        return index_sequence(0, subset.end);
    }
    return {};
}

PointSet gather(const PointSet& points, const std::vector<std::size_t>& indices) {
    PointSet out(indices.size(), points.dim);
    for (std::size_t k = 0; k < indices.size(); ++k) {
        if (indices[k] >= points.size())
            throw Error("subset: point index " + std::to_string(indices[k]) +
                        " beyond the point set's " + std::to_string(points.size()) + " points");
        std::copy_n(points.point(indices[k]), points.dim, out.point(k));
    }
    return out;
}

SubsetSpec parse_subclass(const Scene& scene, const std::string& text) {
    const auto colon = text.rfind(':');
    if (colon == std::string::npos)
        throw Error("--subclass '" + text + "': expected CLASS:Z, e.g. 1:0.5 or red:0");
    const std::string who = text.substr(0, colon), level = text.substr(colon + 1);
    int t = -1;
    std::string names;
    for (std::size_t k = 0; k < scene.classes.size(); ++k) {
        if (scene.classes[k].name == who) t = static_cast<int>(k);
        names += (k ? ", " : "") + scene.classes[k].name;
    }
    const bool numeric = !who.empty() && who.find_first_not_of("0123456789") == std::string::npos;
    if (t < 0 && !numeric)
        throw Error("--subclass '" + text + "': no class named '" + who + "' (classes: " + names +
                    ")");
    if (t < 0) t = static_cast<int>(parse_count(who, "--subclass " + text + ": class"));
    if (t >= static_cast<int>(scene.classes.size()))
        throw Error("--subclass '" + text + "': class index " + who +
                    " out of range (classes: " + names + ")");
    char* end = nullptr;
    const double z = std::strtod(level.c_str(), &end);
    if (level.empty() || *end != '\0')
        throw Error("--subclass '" + text + "': threshold '" + level + "' is not a number");
    SubsetSpec s = SubsetSpec::subclass(scene, t, z);
    check_class(scene, s);
    return s;
}

SubsetSpec parse_index_range(const std::string& text) {
    const auto colon = text.find(':');
    if (colon == std::string::npos) throw Error("--range '" + text + "': expected BEGIN:END");
    return SubsetSpec::index_range(parse_count(text.substr(0, colon), "--range " + text),
                                   parse_count(text.substr(colon + 1), "--range " + text));
}

std::vector<SubsetSpec> default_subsets(const Scene& scene) {
    std::vector<SubsetSpec> candidates = {SubsetSpec::all()};
    if (scene.points.coordinate == ClassCoordinate::Index)
        for (std::size_t t = 0; t < scene.classes.size(); ++t)
            for (double z : default_thresholds(scene, scene.classes[t].function))
                candidates.push_back(SubsetSpec::subclass(scene, static_cast<int>(t), z));
    std::vector<SubsetSpec> out;
    std::set<std::vector<std::size_t>> seen;
    for (const SubsetSpec& s : candidates) {
        std::vector<std::size_t> indices = select_subset(scene, s);
        if (!indices.empty() && seen.insert(std::move(indices)).second) out.push_back(s);
    }
    return out;
}

}  // namespace fsot
