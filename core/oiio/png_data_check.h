#pragma once
#include <string>

#include "core/png_check.h"

namespace fsot {

// "" when the IDAT data of a structurally checked PNG (check_png) inflates to the scanlines its
// header promises; else what is wrong, in one line.
std::string png_data_problem(const unsigned char* data, const PngLayout& layout);

}  // namespace fsot
