#pragma once
#include <nlohmann/json.hpp>
#include <string>

namespace fsot {

// Parses one JSON document more strictly than nlohmann's default reader: a duplicate key in an
// object, anything after the document, a number that overflows a double (1e400) and nesting
// deeper than kMaxJsonDepth are errors. Every error is an Error whose message starts with
// `origin` (the file name, for people) and gives the line, column and key path, in our words
// rather than the library's.
inline constexpr int kMaxJsonDepth = 64;

nlohmann::json parse_strict_json(const std::string& text, const std::string& origin);

}  // namespace fsot
