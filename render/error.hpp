#pragma once
// lightlab::Error: the one exception type that crosses module boundaries; its message is "SOURCE: reason".
#include <stdexcept>
#include <string>

namespace lightlab {

/// A failure caused by input (a model, a settings file, an option): what() reads "SOURCE: reason".
class Error : public std::runtime_error {
 public:
  Error(const std::string& source, const std::string& reason)
      : std::runtime_error(source.empty() ? reason : source + ": " + reason) {}
};

}  // namespace lightlab
