#include "accuracy_request.hpp"

#include <algorithm>

#include "document.hpp"

namespace lightlab {

Settings accuracySettings(const Document& doc, glm::ivec2 viewportPixels) {
  Settings s = doc.current();
  s.output.width = std::clamp(viewportPixels.x, 1, kMaxOutputSide);
  s.output.height = std::clamp(viewportPixels.y, 1, kMaxOutputSide);
  return s;
}

}  // namespace lightlab
