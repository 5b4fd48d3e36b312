#pragma once
#include <cstddef>
#include <string>
#include <vector>

namespace fsot {

// How points get their class coordinate c_i (paper section 4.1).
enum class ClassCoordinate {
    Index,  // C = [0,1], c_i = (i + 0.5) / n
    Pixel,  // C = a T x T toroidal tile, spp consecutive points per pixel, pixels row after row
};

struct ControlPoint {
    double c = 0.0;  // class coordinate in [0,1]
    double w = 0.0;  // value in [0,1]
};

enum class ClassFunctionKind {
    Box,            // w = 1 on [lo, hi), 0 elsewhere
    Staircase,      // w = w_k on [c_k, c_{k+1}); 0 before the first point, w_last after the last
    Linear,         // piecewise linear through the points; end values extend outwards
    Smooth,         // monotone cubic (Fritsch-Carlson) through the points; no overshoot
    PixelBox,       // pixel coordinates: 1 within `radius` pixels (Chebyshev), else 0
    PixelGaussian,  // exp(-r^2 / (2 sigma^2)) of the toroidal pixel offset r
    PixelGaussianPerceptual  // Gaussian reconstruction (sigma) convolved with a Gaussian
                             // perceptual filter (perceptual_sigma), normalised to max 1
};

// Limits of a class function's values (docs/scene-format.md).
inline constexpr int kMaxPixelRadius = 64;    // radius of pixel kernels
inline constexpr double kMaxPixelSigma = 64;  // sigma and perceptual_sigma, in pixels
inline constexpr std::size_t kMaxControlPoints = 65536;

const char* to_string(ClassFunctionKind kind);
ClassFunctionKind class_function_kind_from_string(const std::string& name);  // throws
bool is_pixel_kernel(ClassFunctionKind kind);

// A class function w on the class domain C (paper section 4.1), with values in [0,1] and
// maximum 1. Thresholding it at z gives the subclass {i : w(c_i) > z}.
struct ClassFunction {
    ClassFunctionKind kind = ClassFunctionKind::Box;
    double lo = 0.0, hi = 1.0;         // Box
    std::vector<ControlPoint> points;  // Staircase, Linear, Smooth (sorted by c)
    double sigma = 1.0;                // pixel Gaussian kernels, in pixels
    double perceptual_sigma = 1.0;     // PixelGaussianPerceptual, in pixels
    int radius = -1;                   // pixel kernels: neighbourhood radius; -1 = automatic

    // Index-coordinate functions: w(c) for c in [0,1].
    double operator()(double c) const;

    // Pixel kernels: weight of a pixel at toroidal offset (dx, dy) from the class's pixel.
    double pixel_weight(int dx, int dy) const;
    // Neighbourhood radius actually used by a pixel kernel.
    int pixel_radius() const;
    // pixel_weight(dx, dy) for |dx|, |dy| <= r, row after row ((2r + 1)^2 values, dy = -r first),
    // in O(r^2 + r perceptual radius) for every kernel.
    std::vector<double> pixel_weights(int r) const;

    // Throws an Error naming `where` if the function is malformed (unsorted or out-of-range
    // points, max != 1, non-positive sigma, ...).
    void validate(const std::string& where) const;

    static ClassFunction box(double lo, double hi);
    static ClassFunction staircase(std::vector<ControlPoint> points);
    static ClassFunction linear(std::vector<ControlPoint> points);
    static ClassFunction smooth(std::vector<ControlPoint> points);
    static ClassFunction pixel_box(int radius = 0);
    static ClassFunction pixel_gaussian(double sigma, int radius = -1);
    static ClassFunction pixel_gaussian_perceptual(double sigma, double perceptual_sigma,
                                                   int radius = -1);
};

}  // namespace fsot
