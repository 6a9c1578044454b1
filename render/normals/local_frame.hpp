#pragma once
// Private to lightlab_render (render/normals*): positions moved into a local frame about unit size, for
// meshes whose area or Max weights leave float's range where they are.
#include <glm/glm.hpp>
#include <vector>

#include "internal.hpp"

namespace lightlab::normals_detail {

/// (p - c) * 2^-k, with 2^k about the largest half side of the finite positions' box and c its centre
/// (or 0 where the scaled positions stay below 2^64: then the frame is exact),
/// computed in double and rounded once: a similarity, so it changes no normal, and it brings any finite
/// float mesh to about [-1, 1]. Non-finite positions stay non-finite. Empty when the box is empty or
/// its largest half side is within 2^-keepExp .. 2^keepExp already (the weights fit as they are; where
/// the mesh lies does not matter to them).
std::vector<glm::vec3> localFramePositions(const std::vector<glm::vec3>& positions, int keepExp);

}  // namespace lightlab::normals_detail
