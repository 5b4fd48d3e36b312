#pragma once
// One include for Catch2 2.x (single header, Debian 12) and 3.x (split headers).
#include <string>
#ifdef FSOT_CATCH3
#include <catch2/catch_all.hpp>
using Catch::Approx;  // a global name in 2.x, namespaced in 3.x
// 3.x renamed the substring matcher (its Contains matches a range's element).
inline auto contains_text(const std::string& s) { return Catch::Matchers::ContainsSubstring(s); }
#else
#include <catch2/catch.hpp>
inline auto contains_text(const std::string& s) { return Catch::Matchers::Contains(s); }
#endif
