#include "json_bounds.hpp"

#include "error.hpp"

namespace lightlab {

void checkJsonBounds(const std::string& source, std::string_view text, int maxDepth, std::uint64_t maxBytes) {
  if (text.size() > maxBytes) {
    throw Error(source, "the JSON is " + std::to_string(text.size()) + " bytes, more than the " +
                            std::to_string(maxBytes) + " this reader takes");
  }
  int depth = 0;
  bool inString = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (inString) {
      if (c == '\\')
        ++i;  // the escaped character, whatever it is, cannot end the string
      else if (c == '"')
        inString = false;
      continue;
    }
    if (c == '"') {
      inString = true;
    } else if (c == '[' || c == '{') {
      if (++depth > maxDepth) {
        throw Error(source, "the JSON nests arrays and objects deeper than " + std::to_string(maxDepth) +
                                " levels (at byte " + std::to_string(i) + ")");
      }
    } else if (c == ']' || c == '}') {
      --depth;  // a stray closer is the parser's to report
    }
  }
}

}  // namespace lightlab
