#pragma once
// One include for Catch2 2.x (single header, Debian 12) and 3.x (split headers).
#ifdef FSOT_CATCH3
#include <catch2/catch_all.hpp>
using Catch::Approx;  // Catch2 2 has it at global scope
#else
#include <catch2/catch.hpp>
#endif
