#pragma once
// An image with alpha as it shows on paper. OpenImageIO hands colour premultiplied by alpha
// (associated: a transparent pixel reads as black, whatever colour the file stores under it), so
// a pixel of coverage a and colour c shows c + (1 - a) on white paper and c on black paper.
// Ink densities (mono, CMYK) are taken from the image on white: its transparent areas are paper,
// not the darkest ink (docs/stippling.md, "Tone").
#include "core/image.h"

namespace fsot {

// True when the image has an alpha channel (grey + alpha, RGBA).
bool has_alpha(const Image& image);

// `image` over white paper: every colour channel c becomes c + (1 - alpha); alpha stays as it is.
// An image without alpha comes back unchanged.
Image on_white_paper(const Image& image);

}  // namespace fsot
