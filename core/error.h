#pragma once
#include <stdexcept>
#include <string>

namespace fsot {

// Every user-facing failure is an Error with a one-line message for people; the
// executables catch it once at the top.
class Error : public std::runtime_error {
  public:
    explicit Error(const std::string& message) : std::runtime_error(message) {}
};

// A computation stopped because its caller asked it to (a cancel flag it was given): not a
// failure to report, the caller drops the result.
class Cancelled : public Error {
  public:
    Cancelled() : Error("cancelled") {}
};

}  // namespace fsot
