#pragma once
// The EXIF/TIFF orientation tag: how a stored image is turned to be shown upright. Cameras and
// phones store a portrait photograph as the sensor read it (landscape) with orientation 6 or 8,
// and every viewer turns it; a stippling of the stored pixels would lie on its side. Header-only:
// the OpenImageIO module (core/oiio/image_oiio.cpp) applies it as it reads.
#include <cstddef>

#include "core/image.h"

namespace fsot {

// `stored` as it is shown under EXIF orientation `orientation` (1: as stored, 2: mirrored left
// to right, 3: turned 180 degrees, 4: mirrored top to bottom, 5: transposed, 6: turned 90 degrees
// clockwise, 7: transversed, 8: turned 90 degrees anticlockwise). Any other value is taken as 1
// (the tag's default). Orientations 5 to 8 swap the width and the height.
inline Image shown_upright(const Image& stored, int orientation) {
    if (orientation < 2 || orientation > 8) return stored;
    const int w = stored.width, h = stored.height, nc = stored.channels;
    const bool swap = orientation >= 5;
    Image out;
    out.width = swap ? h : w;
    out.height = swap ? w : h;
    out.channels = nc;
    out.pixels.resize(stored.pixels.size());
    for (int y = 0; y < out.height; ++y)
        for (int x = 0; x < out.width; ++x) {
            int sx = x, sy = y;  // the stored pixel shown at (x, y)
            switch (orientation) {
            case 2: sx = w - 1 - x; break;
            case 3: sx = w - 1 - x, sy = h - 1 - y; break;
            case 4: sy = h - 1 - y; break;
            case 5: sx = y, sy = x; break;
            case 6: sx = y, sy = h - 1 - x; break;
            case 7: sx = w - 1 - y, sy = h - 1 - x; break;
            case 8: sx = w - 1 - y, sy = x; break;
            }
            const std::size_t from = (std::size_t(sy) * w + sx) * nc,
                              to = (std::size_t(y) * out.width + x) * nc;
            for (int c = 0; c < nc; ++c) out.pixels[to + c] = stored.pixels[from + c];
        }
    return out;
}

}  // namespace fsot
