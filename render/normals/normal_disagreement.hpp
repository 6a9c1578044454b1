#pragma once
// How far the smoothing methods disagree: per vertex, the largest angle between the normals any two
// weightings give it. The accuracy report's disagreement and the editor's error map both read it.
#include <glm/glm.hpp>
#include <vector>

#include "scene.hpp"

namespace lightlab {

/// The vertices some triangle of `mesh` uses.
std::vector<bool> usedVertices(const Mesh& mesh);

/// Per vertex, the largest angle in degrees between any two of `normals` (each one normal per vertex,
/// all of the same size); 0 at a vertex `used` leaves out, and for fewer than two.
std::vector<float> largestAngleDeg(const std::vector<std::vector<glm::vec3>>& normals,
                                   const std::vector<bool>& used);

/// Per vertex of `mesh` (vertex normals, welded first when `weld`, crease off), the largest angle in
/// degrees between the normals any two weightings (uniform, area, angle, Max) give it; 0 at vertices no
/// triangle uses.
std::vector<float> weightingDisagreementDeg(const Mesh& mesh, bool weld);

}  // namespace lightlab
