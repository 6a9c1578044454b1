#pragma once
// What the editor's Accuracy window measures, put so that lightlab-render can be asked the same: the
// document's settings (its camera the orbit's), the output the viewport's size in pixels. Measured with
// measureAccuracyFor, as `lightlab-render --settings SAVED --size WxH --accuracy` does, both give the
// same report.
#include <glm/glm.hpp>

#include "settings.hpp"

namespace lightlab {

class Document;

/// The document's current settings with the output `viewportPixels` in size (each side at least 1).
Settings accuracySettings(const Document& doc, glm::ivec2 viewportPixels);

}  // namespace lightlab
