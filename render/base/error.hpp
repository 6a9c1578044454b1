#pragma once
// lightlab::Error: the one exception type that crosses module boundaries; its message is "SOURCE: reason".
#include <stdexcept>
#include <string>

#include "quote.hpp"

namespace lightlab {

/// A failure caused by input (a model, a settings file, an option): what() reads "SOURCE: reason",
/// always one line of bounded length (quote.hpp's printable and oneLine), whatever the file or library put in
/// it.
class Error : public std::runtime_error {
 public:
  Error(const std::string& source, const std::string& reason)
      : std::runtime_error(source.empty() ? oneLine(reason) : printable(source) + ": " + oneLine(reason)) {}
};

}  // namespace lightlab
