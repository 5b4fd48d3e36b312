#pragma once
// One include for Catch2 2.x (single header, Debian 12) and 3.x (split headers).
#ifdef FSOT_CATCH3
#include <catch2/catch_all.hpp>
using Catch::Approx;  // a global name in 2.x, namespaced in 3.x
#else
#include <catch2/catch.hpp>
#endif
