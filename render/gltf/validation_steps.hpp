#pragma once
// Internal to the glTF validation: its steps, split between the data checks (buffers, accessors and
// what they hold) and the structure checks (meshes, nodes, scenes, references).
#include <string>

#include "error.hpp"
#include "internal.hpp"
#include "gltf/validation.hpp"

namespace lightlab::gltf {

/// What every step sees: the file for messages, the model, and the validated model being filled in.
struct Validation {
  const std::string& path;
  const tinygltf::Model& model;
  ValidatedModel& out;

  [[noreturn]] void fail(const std::string& reason) const { throw Error(path, reason); }
  /// Every int reference: -1 means absent only where the spec allows absence.
  void checkIndex(int index, std::size_t count, const std::string& what, bool optional) const;
  AccessorContext context(const std::string& label) const { return {path, label}; }
};

// Data checks (validate_data.cpp), in the order validateModel runs them.
void checkBufferViews(const Validation& v);
/// Also fills out.accessors with the checked views.
void checkAccessors(const Validation& v);
void checkAttributeFormat(const Validation& v, const std::string& name, std::size_t accIndex,
                          const std::string& where);
void checkTangentSigns(const Validation& v, std::size_t accIndex, const std::string& where);
/// Stores the checked list in out.checkedIndices.
void checkIndexValues(const Validation& v, std::size_t accIndex, std::size_t vertexCount,
                      const std::string& where);
void checkAccessorFloats(const Validation& v, const std::vector<bool>& usedAsNormal,
                         const std::vector<bool>& usedOtherwise);

// Structure checks (validate_structure.cpp).
void checkMeshes(const Validation& v);
/// Also fills out.parent.
void checkNodes(const Validation& v);
void checkScenes(const Validation& v);
void checkOtherReferences(const Validation& v);

}  // namespace lightlab::gltf
