#include "gltf/validation.hpp"

#include <exception>

#include "gltf/validation_steps.hpp"

namespace lightlab::gltf {
namespace {

struct AccessorUses {
  std::vector<bool> asNormal;
  std::vector<bool> otherwise;
};

void noteUse(const tinygltf::Model& model, ValidatedModel& out, AccessorUses& uses, int accessor,
             const std::string& use, bool asNormal) {
  if (accessor < 0 || std::size_t(accessor) >= model.accessors.size()) return;
  const auto i = std::size_t(accessor);
  if (out.accessorUse[i].empty()) out.accessorUse[i] = use;
  (asNormal ? uses.asNormal : uses.otherwise)[i] = true;
}

AccessorUses collectAccessorUses(const tinygltf::Model& model, ValidatedModel& out) {
  const std::size_t n = model.accessors.size();
  out.accessorUse.assign(n, std::string());
  AccessorUses uses{std::vector<bool>(n, false), std::vector<bool>(n, false)};
  for (std::size_t m = 0; m < model.meshes.size(); ++m) {
    const auto& prims = model.meshes[m].primitives;
    for (std::size_t p = 0; p < prims.size(); ++p) {
      const std::string where = "of mesh " + std::to_string(m) + " primitive " + std::to_string(p);
      for (const auto& [name, acc] : prims[p].attributes)
        noteUse(model, out, uses, acc, name + " " + where, name == "NORMAL");
      noteUse(model, out, uses, prims[p].indices, "indices " + where, false);
      for (std::size_t t = 0; t < prims[p].targets.size(); ++t) {
        for (const auto& [name, acc] : prims[p].targets[t]) {
          noteUse(model, out, uses, acc, name + " of morph target " + std::to_string(t) + " " + where,
                  name == "NORMAL");
        }
      }
    }
  }
  return uses;
}

}  // namespace

std::string ValidatedModel::accessorLabel(std::size_t i) const {
  std::string label = "accessor " + std::to_string(i);
  if (i < accessorUse.size() && !accessorUse[i].empty()) label += " (" + accessorUse[i] + ")";
  return label;
}

void Validation::checkIndex(int index, std::size_t count, const std::string& what, bool optional) const {
  if (optional && index == -1) return;
  if (index < 0 || std::size_t(index) >= count) {
    fail(what + " refers to " + std::to_string(index) + ", which does not exist (there are " +
         std::to_string(count) + ")");
  }
}

ValidatedModel validateModel(const tinygltf::Model& model, LoadContext& context) {
  ValidatedModel out;
  out.model = &model;
  std::vector<IndexCheck> indexChecks;
  const Validation v{context.path(), model, out, &indexChecks};
  context.report(LoadStage::Validating, 0.0);
  const AccessorUses uses = collectAccessorUses(model, out);
  checkBufferViews(v);
  checkAccessors(v);
  // The structure first, queueing the index lists it meets; their values after, on both threads. A
  // serial run checks each list where it meets it, so a structure error counts only once the lists
  // queued before it have passed, and the floats (checked last) only without one.
  std::exception_ptr structureError;
  try {
    checkMeshes(v);
    checkNodes(v);
    checkScenes(v);
    checkOtherReferences(v);
  } catch (const Error&) {
    structureError = std::current_exception();
  }
  const FloatChecks floats{uses.asNormal, uses.otherwise};
  checkValues(v, structureError ? nullptr : &floats, context);
  if (structureError) std::rethrow_exception(structureError);
  context.report(LoadStage::Validating, 1.0);
  return out;
}

}  // namespace lightlab::gltf
