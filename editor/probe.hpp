#pragma once
// CPU picking and the pixel probe: which triangle is under the mouse, and how the seed's lighting
// splits that pixel's colour into ambient and diffuse parts. No GL, so it runs in unit tests.
#include <functional>
#include <glm/glm.hpp>
#include <string>

#include "normal_matrix.hpp"
#include "normals.hpp"
#include "scene.hpp"
#include "settings.hpp"

namespace lightlab {

struct Ray {
  glm::vec3 origin{0.0f};
  glm::vec3 direction{0.0f, 0.0f, -1.0f};  ///< unit
};

/// The world-space ray through `pixel` (top-left origin, pixel centres at +0.5) of a viewport.
Ray pixelRay(const glm::mat4& view, const glm::mat4& proj, glm::vec2 pixel, glm::vec2 viewportSize);

/// Projects a world point to viewport pixels (top-left origin); false if behind the camera.
bool projectToPixel(const glm::mat4& view, const glm::mat4& proj, const glm::vec3& world,
                    glm::vec2 viewportSize, glm::vec2& pixel);

/// The nearest visible triangle along a ray.
struct SurfaceHit {
  bool hit = false;
  float distance = 0.0f;  ///< along the ray, world units
  int instance = -1;
  int triangle = -1;            ///< index into the shaded mesh's triangles
  glm::vec3 barycentric{0.0f};  ///< weights of the triangle's three vertices
  glm::vec3 position{0.0f};     ///< world
  bool backFace = false;
};

/// The vertex streams the renderer draws for scene mesh `mesh` (its normals under the current settings).
using ShadedMeshSource = std::function<const ShadedMesh&(int mesh)>;

/// Casts `ray` against every instance. Back faces of single-sided materials are skipped, as the
/// renderer culls them.
SurfaceHit pickSurface(const Ray& ray, const Scene& scene, const ShadedMeshSource& shaded);

/// Which sides of an instance's triangles a ray can hit: its material's double-sidedness, and -1 when its
/// transform mirrors (which turns the winding).
struct InstanceSides {
  bool doubleSided = false;
  float mirror = 1.0f;
};
InstanceSides instanceSides(const Scene& scene, const MeshInstance& inst);
/// `ray` in the object space of instance `instance` of `scene`, and the inverse world matrix that took it
/// there; false for an instance without a valid mesh or whose matrix gives non-finite numbers. Shared
/// by pickSurface and ProbeLocator.
bool instanceRay(const Scene& scene, std::size_t instance, const Ray& ray, Ray& local, glm::mat4& toObject);
/// The probe's ray test (Möller–Trumbore) of triangle `t` of `sm` with the ray in object space `local`:
/// if it is hit nearer than `bestT` on a side the instance shows, records the hit in `best` (its position
/// on the world ray `world`, which shares the ray parameter) and lowers `bestT`. Shared by pickSurface and
/// ProbeLocator so both give the same numbers.
bool hitTriangle(const ShadedMesh& sm, std::uint32_t t, const Ray& local, const Ray& world,
                 const InstanceSides& sides, int instance, float& bestT, SurfaceHit& best);

/// What the probe shows for one pixel: the quantities of the seed's equation there.
struct ProbeSample {
  bool valid = false;
  glm::vec3 position{0.0f};
  glm::vec3 normal{0.0f, 0.0f, 1.0f};  ///< world, unit: what the lighting uses
  glm::vec3 toLight{0.0f};             ///< -direction, unit
  float angleDeg = 0.0f;               ///< between normal and toLight
  float cosTheta = 0.0f;    ///< max(0, N·L) as the pixel uses it (interpolated for vertex shading)
  float signedCos = 0.0f;   ///< N·L before the clamp (of the interpolated normal): below 0 faces away
  glm::vec3 surface{1.0f};  ///< texture × factor × vertex colour (linear under output.srgb)
  glm::vec3 ambient{0.0f};  ///< surface × colour × ambient
  glm::vec3 diffuse{0.0f};  ///< surface × colour × diffuse × cos θ
  glm::vec3 result{0.0f};   ///< clamp(ambient + diffuse), sRGB-encoded under output.srgb: the pixel
};

/// Evaluates the lighting at `hit` as the shaders do for `settings` (fragment or vertex shading).
ProbeSample probeSurface(const SurfaceHit& hit, const Scene& scene, const ShadedMesh& shaded,
                         const Settings& settings);

/// The probe's cosine line: "cos = -0.276 (clamped to 0)" where the surface faces away, "cos = 0.853"
/// otherwise; under vertex shading the interpolated value the pixel uses, and the signed one beside it.
std::string probeCosineText(const ProbeSample& sample, Shading shading);
/// The seed's equation, then on a second line with this pixel's numbers, the light's colour included:
/// "      = surface x (1.00, 1.00, 1.00) x (0.100 + 0.800 x 0.853)".
std::string probeFormulaText(const ProbeSample& sample, const DirectionalLight& light);

}  // namespace lightlab
