#pragma once
// Internal to the glTF validation: its steps, split between the data checks (buffers, accessors and
// what they hold) and the structure checks (meshes, nodes, scenes, references).
#include <string>
#include <vector>

#include "error.hpp"
#include "gltf/load_context.hpp"
#include "gltf/validation.hpp"
#include "internal.hpp"

namespace lightlab::gltf {

/// An index list whose values are still to be read and checked against its primitive's vertex count.
struct IndexCheck {
  std::size_t accessor = 0;
  std::size_t vertexCount = 0;
  std::string where;  // "of mesh M primitive P", for messages
};

/// What every step sees: the file for messages, the model, the validated model being filled in, and the
/// index lists the structure checks met, in the order they met them.
struct Validation {
  const std::string& path;
  const tinygltf::Model& model;
  ValidatedModel& out;
  std::vector<IndexCheck>* indexChecks;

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
/// Queues the list in v.indexChecks; checkValues reads and checks it.
void checkIndexValues(const Validation& v, std::size_t accIndex, std::size_t vertexCount,
                      const std::string& where);

/// Which accessors hold floats that must be finite: NORMALs alone may not be (conversion warns).
struct FloatChecks {
  const std::vector<bool>& usedAsNormal;
  const std::vector<bool>& usedOtherwise;
};
/// The value checks (validation_values.cpp), split across both threads where the context allows: the
/// queued index lists (stored in out.checkedIndices), then, with `floats`, every float accessor. Throws
/// the error a serial run of them in that order meets first.
void checkValues(const Validation& v, const FloatChecks* floats, LoadContext& context);

// Structure checks (validate_structure.cpp).
void checkMeshes(const Validation& v);
/// Also fills out.parent.
void checkNodes(const Validation& v);
void checkScenes(const Validation& v);
void checkOtherReferences(const Validation& v);

}  // namespace lightlab::gltf
