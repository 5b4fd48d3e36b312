#include "core/class_function.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/error.h"

namespace fsot {
namespace {

struct KindName {
    ClassFunctionKind kind;
    const char* name;
};
constexpr KindName kKindNames[] = {
    {ClassFunctionKind::Box, "box"},
    {ClassFunctionKind::Staircase, "staircase"},
    {ClassFunctionKind::Linear, "linear"},
    {ClassFunctionKind::Smooth, "smooth"},
    {ClassFunctionKind::PixelBox, "pixel_box"},
    {ClassFunctionKind::PixelGaussian, "pixel_gaussian"},
    {ClassFunctionKind::PixelGaussianPerceptual, "pixel_gaussian_perceptual"},
};

// Index of the last control point with c_k <= c, or -1.
int segment(const std::vector<ControlPoint>& p, double c) {
    auto it = std::upper_bound(p.begin(), p.end(), c,
                               [](double v, const ControlPoint& q) { return v < q.c; });
    return static_cast<int>(it - p.begin()) - 1;
}

double linear_value(const std::vector<ControlPoint>& p, double c) {
    int k = segment(p, c);
    if (k < 0) return p.front().w;
    if (k >= static_cast<int>(p.size()) - 1) return p.back().w;
    double t = (c - p[k].c) / (p[k + 1].c - p[k].c);
    return p[k].w + t * (p[k + 1].w - p[k].w);
}

// Fritsch-Carlson monotone cubic Hermite interpolation: slopes are limited so that the curve
// never overshoots its control values (w stays within [0,1], monotone pieces stay monotone).
double smooth_value(const std::vector<ControlPoint>& p, double c) {
    const int n = static_cast<int>(p.size());
    int k = segment(p, c);
    if (k < 0) return p.front().w;
    if (k >= n - 1) return p.back().w;
    auto secant = [&](int i) { return (p[i + 1].w - p[i].w) / (p[i + 1].c - p[i].c); };
    auto slope = [&](int i) {
        if (i == 0) return n > 1 ? secant(0) : 0.0;
        if (i == n - 1) return secant(n - 2);
        double d0 = secant(i - 1), d1 = secant(i);
        if (d0 * d1 <= 0) return 0.0;
        // weighted harmonic mean (Fritsch-Butland), which satisfies the monotonicity bound
        double h0 = p[i].c - p[i - 1].c, h1 = p[i + 1].c - p[i].c;
        return 3 * (h0 + h1) / ((2 * h1 + h0) / d0 + (h1 + 2 * h0) / d1);
    };
    double d = secant(k), m0 = slope(k), m1 = slope(k + 1);
    if (d == 0) {
        m0 = m1 = 0;
    } else {
        double a = m0 / d, b = m1 / d, s = a * a + b * b;
        if (s > 9) {
            double tau = 3 / std::sqrt(s);
            m0 = tau * a * d;
            m1 = tau * b * d;
        }
    }
    double h = p[k + 1].c - p[k].c, t = (c - p[k].c) / h, t2 = t * t, t3 = t2 * t;
    double v = (2 * t3 - 3 * t2 + 1) * p[k].w + (t3 - 2 * t2 + t) * h * m0 +
               (-2 * t3 + 3 * t2) * p[k + 1].w + (t3 - t2) * h * m1;
    return std::clamp(v, 0.0, 1.0);  // rounding only: the limited slopes keep v in range
}

double gaussian(double r2, double sigma) { return std::exp(-r2 / (2 * sigma * sigma)); }

// The perceptual kernel is the discrete convolution, on the pixel grid, of the reconstruction
// Gaussian (sigma) with the perceptual Gaussian (perceptual_sigma), divided by its value at the
// centre so that the maximum is 1. Both Gaussians are products of a function of dx and one of dy,
// so the 2D sum over the (2 rp + 1)^2 grid is the product of two 1D sums: profile(dx) profile(dy)
// with profile(x) = sum_u g_p(u) g_s(x - u), u in [-rp, rp]. A weight costs O(rp), not O(rp^2),
// and a table of the kernel O(r rp) (set-up was 51 s at perceptual_sigma 100 before).
double perceptual_profile(const ClassFunction& f, int x) {
    const int rp = static_cast<int>(std::ceil(3 * f.perceptual_sigma));
    double s = 0;
    for (int u = -rp; u <= rp; ++u)
        s += gaussian(double(u) * u, f.perceptual_sigma) *
             gaussian(double(x - u) * (x - u), f.sigma);
    return s;
}

std::string sigma_limit() { return std::to_string(static_cast<int>(kMaxPixelSigma)); }

}  // namespace

const char* to_string(ClassFunctionKind kind) {
    for (const auto& k : kKindNames)
        if (k.kind == kind) return k.name;
    return "?";
}

ClassFunctionKind class_function_kind_from_string(const std::string& name) {
    for (const auto& k : kKindNames)
        if (name == k.name) return k.kind;
    std::string known;
    for (const auto& k : kKindNames) known += std::string(known.empty() ? "" : ", ") + k.name;
    throw Error("unknown class function type '" + name + "' (known: " + known + ")");
}

bool is_pixel_kernel(ClassFunctionKind kind) {
    return kind == ClassFunctionKind::PixelBox || kind == ClassFunctionKind::PixelGaussian ||
           kind == ClassFunctionKind::PixelGaussianPerceptual;
}

double ClassFunction::operator()(double c) const {
    switch (kind) {
    case ClassFunctionKind::Box: return (c >= lo && c < hi) ? 1.0 : 0.0;
    case ClassFunctionKind::Staircase: {
        int k = segment(points, c);
        return k < 0 ? 0.0 : points[k].w;
    }
    case ClassFunctionKind::Linear: return linear_value(points, c);
    case ClassFunctionKind::Smooth: return smooth_value(points, c);
    default: return 0.0;
    }
}

int ClassFunction::pixel_radius() const {
    if (radius >= 0) return radius;
    switch (kind) {
    case ClassFunctionKind::PixelBox: return 0;
    case ClassFunctionKind::PixelGaussian: return static_cast<int>(std::ceil(3 * sigma));
    case ClassFunctionKind::PixelGaussianPerceptual:
        return static_cast<int>(
            std::ceil(3 * std::sqrt(sigma * sigma + perceptual_sigma * perceptual_sigma)));
    default: return 0;
    }
}

double ClassFunction::pixel_weight(int dx, int dy) const {
    const int r = pixel_radius();
    if (std::abs(dx) > r || std::abs(dy) > r) return 0.0;
    switch (kind) {
    case ClassFunctionKind::PixelBox: return 1.0;
    case ClassFunctionKind::PixelGaussian:
        return gaussian(double(dx) * dx + double(dy) * dy, sigma);
    case ClassFunctionKind::PixelGaussianPerceptual: {
        const double centre = perceptual_profile(*this, 0);
        return (perceptual_profile(*this, dx) / centre) * (perceptual_profile(*this, dy) / centre);
    }
    default: return 0.0;
    }
}

std::vector<double> ClassFunction::pixel_weights(int r) const {
    const std::size_t side = 2 * static_cast<std::size_t>(r) + 1;
    std::vector<double> w(side * side);
    if (kind == ClassFunctionKind::PixelGaussianPerceptual) {
        // the 1D profile once, then products: the same values pixel_weight() gives
        const int used = pixel_radius();
        const double centre = perceptual_profile(*this, 0);
        std::vector<double> p(side);
        for (int x = -r; x <= r; ++x)
            p[x + r] = std::abs(x) > used ? 0.0 : perceptual_profile(*this, x) / centre;
        for (int y = -r; y <= r; ++y)
            for (int x = -r; x <= r; ++x) w[(y + r) * side + (x + r)] = p[x + r] * p[y + r];
        return w;
    }
    for (int y = -r; y <= r; ++y)
        for (int x = -r; x <= r; ++x) w[(y + r) * side + (x + r)] = pixel_weight(x, y);
    return w;
}

void ClassFunction::validate(const std::string& where) const {
    auto fail = [&](const std::string& key, const std::string& what) {
        throw Error(where + key + ": " + what);
    };
    switch (kind) {
    case ClassFunctionKind::Box:
        if (!(lo >= 0 && lo < hi && hi <= 1)) fail(".lo", "box needs 0 <= lo < hi <= 1");
        return;
    case ClassFunctionKind::Staircase:
    case ClassFunctionKind::Linear:
    case ClassFunctionKind::Smooth: {
        if (points.empty()) fail(".points", "needs at least one control point");
        if (points.size() > kMaxControlPoints)
            fail(".points", std::to_string(points.size()) + " control points, at most " +
                                std::to_string(kMaxControlPoints));
        double wmax = 0;
        for (std::size_t k = 0; k < points.size(); ++k) {
            const auto& p = points[k];
            std::string at = ".points[" + std::to_string(k) + "]";
            if (!(p.c >= 0 && p.c <= 1)) fail(at + ".c", "must be in [0, 1]");
            if (!(p.w >= 0 && p.w <= 1)) fail(at + ".w", "must be in [0, 1]");
            if (k > 0 && !(p.c > points[k - 1].c))
                fail(at + ".c", "control points must have strictly increasing c");
            wmax = std::max(wmax, p.w);
        }
        if (wmax != 1.0) {
            std::ostringstream s;
            s << "maximum value is " << wmax << ", must be exactly 1 (paper eq. 5)";
            fail(".points", s.str());
        }
        return;
    }
    case ClassFunctionKind::PixelGaussianPerceptual:
        if (!(perceptual_sigma > 0 && perceptual_sigma <= kMaxPixelSigma))
            fail(".perceptual_sigma", "must be in (0, " + sigma_limit() + "] pixels");
        [[fallthrough]];
    case ClassFunctionKind::PixelGaussian:
        if (!(sigma > 0 && sigma <= kMaxPixelSigma))
            fail(".sigma", "must be in (0, " + sigma_limit() + "] pixels");
        [[fallthrough]];
    case ClassFunctionKind::PixelBox:
        if (radius < -1 || radius > kMaxPixelRadius)
            fail(".radius", "must be -1 (automatic) or 0 to " + std::to_string(kMaxPixelRadius));
        return;
    }
}

ClassFunction ClassFunction::box(double lo, double hi) {
    ClassFunction f;
    f.kind = ClassFunctionKind::Box;
    f.lo = lo;
    f.hi = hi;
    return f;
}
static ClassFunction curve(ClassFunctionKind kind, std::vector<ControlPoint> points) {
    ClassFunction f;
    f.kind = kind;
    f.points = std::move(points);
    return f;
}
ClassFunction ClassFunction::staircase(std::vector<ControlPoint> p) {
    return curve(ClassFunctionKind::Staircase, std::move(p));
}
ClassFunction ClassFunction::linear(std::vector<ControlPoint> p) {
    return curve(ClassFunctionKind::Linear, std::move(p));
}
ClassFunction ClassFunction::smooth(std::vector<ControlPoint> p) {
    return curve(ClassFunctionKind::Smooth, std::move(p));
}
ClassFunction ClassFunction::pixel_box(int radius) {
    ClassFunction f;
    f.kind = ClassFunctionKind::PixelBox;
    f.radius = radius;
    return f;
}
ClassFunction ClassFunction::pixel_gaussian(double sigma, int radius) {
    ClassFunction f;
    f.kind = ClassFunctionKind::PixelGaussian;
    f.sigma = sigma;
    f.radius = radius;
    return f;
}
ClassFunction ClassFunction::pixel_gaussian_perceptual(double sigma, double perceptual_sigma,
                                                       int radius) {
    ClassFunction f = pixel_gaussian(sigma, radius);
    f.kind = ClassFunctionKind::PixelGaussianPerceptual;
    f.perceptual_sigma = perceptual_sigma;
    return f;
}

}  // namespace fsot
