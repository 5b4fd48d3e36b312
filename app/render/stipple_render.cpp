// Rendering stipples with cairo: one drawing code for PNG and PDF (SVG: stipple_drawing.cpp). Each
// ink is drawn as one group of opaque dots, and the groups are combined with the paper's blend
// mode: inks multiply on white (overlapping cyan and yellow make green, as on paper), lights screen
// on black (red and green make yellow, as added light would).
#include <cairo-pdf.h>
#include <cairo.h>

#include <cmath>
#include <cstdio>
#include <memory>

#include "app/render/stipple_drawing.h"
#include "core/error.h"
#include "core/numbers.h"

namespace fsot {
namespace {

std::string extension_of(const std::string& path) {
    std::string e = path.substr(path.find_last_of('.') + 1);
    for (char& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return e;
}

void draw(cairo_t* cr, const StippleDrawing& d, const PointSet& points, double scale,
          double height) {
    const bool white = d.paper == Paper::White;
    cairo_set_source_rgb(cr, white ? 1 : 0, white ? 1 : 0, white ? 1 : 0);
    cairo_paint(cr);
    for (std::size_t ink = 0; ink < d.inks.size(); ++ink) {
        cairo_push_group(cr);
        const auto& c = d.inks[ink];
        cairo_set_source_rgb(cr, c[0], c[1], c[2]);
        for (std::size_t i = 0; i < points.size(); ++i) {
            if (d.ink_of_point[i] != int(ink)) continue;
            const double x = points.at(i, 0) * scale, y = height - points.at(i, 1) * scale;
            cairo_new_sub_path(cr);
            cairo_arc(cr, x, y, 0.5 * d.diameter_of(i) * scale, 0, 2 * kPi);
        }
        cairo_fill(cr);
        cairo_pop_group_to_source(cr);
        cairo_set_operator(cr, d.inks.size() == 1 || !d.blend ? CAIRO_OPERATOR_OVER
                               : white                        ? CAIRO_OPERATOR_MULTIPLY
                                                              : CAIRO_OPERATOR_SCREEN);
        cairo_paint(cr);
        cairo_set_operator(cr, CAIRO_OPERATOR_OVER);
    }
}

void check(cairo_status_t status, const std::string& path) {
    if (status != CAIRO_STATUS_SUCCESS)
        throw Error("cannot write '" + path + "': " + cairo_status_to_string(status));
}

}  // namespace

bool can_render_stipples() { return true; }

void render_stipples(const std::string& path, const StippleDrawing& d, const PointSet& points,
                     int png_pixels, double page_mm) {
    if (points.dim < 2) throw Error("'" + path + "': stipples need two coordinates");
    const std::string ext = extension_of(path);
    if (ext == "svg") return write_stipple_svg(path, d, points, page_mm);
    // written next to the target and renamed into place: a failure leaves nothing behind
    const std::string tmp = path + ".partial";
    try {
        if (ext == "png") {
            const double scale = png_pixels;  // the unit square's side, in pixels
            const int w = std::max(1, int(std::lround(d.extent_x * scale)));
            const int h = std::max(1, int(std::lround(d.extent_y * scale)));
            std::unique_ptr<cairo_surface_t, void (*)(cairo_surface_t*)> surface(
                cairo_image_surface_create(CAIRO_FORMAT_RGB24, w, h), cairo_surface_destroy);
            cairo_t* cr = cairo_create(surface.get());
            draw(cr, d, points, scale, h);
            cairo_destroy(cr);
            check(cairo_surface_write_to_png(surface.get(), tmp.c_str()), path);
        } else if (ext == "pdf") {
            const double scale = page_mm / 25.4 * 72;  // points (1/72 inch)
            const double w = d.extent_x * scale, h = d.extent_y * scale;
            cairo_surface_t* surface = cairo_pdf_surface_create(tmp.c_str(), w, h);
            check(cairo_surface_status(surface), path);
            cairo_t* cr = cairo_create(surface);
            draw(cr, d, points, scale, h);
            cairo_destroy(cr);
            cairo_surface_finish(surface);
            const cairo_status_t status = cairo_surface_status(surface);
            cairo_surface_destroy(surface);
            check(status, path);
        } else {
            throw Error("'" + path + "': unknown drawing extension (known: .png, .svg, .pdf)");
        }
    } catch (...) {
        std::remove(tmp.c_str());
        throw;
    }
    if (std::rename(tmp.c_str(), path.c_str()) != 0) {
        std::remove(tmp.c_str());
        throw Error("cannot write '" + path + "' (rename failed)");
    }
}

}  // namespace fsot
