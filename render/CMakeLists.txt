# The render library: no window, no UI. It links no GL provider either: each executable links exactly
# one (libOSMesa headless, libGL in the editor), which resolves the core-profile prototypes.
add_library(lightlab_render STATIC
  accuracy.cpp
  accuracy_exact.cpp
  accuracy_names.cpp
  accuracy_normals.cpp
  accuracy_renders.cpp
  accuracy_report.cpp
  accuracy_report_svg.cpp
  atomic_file.cpp
  builtin_models.cpp
  camera.cpp
  default_light.cpp
  gltf_export.cpp
  gltf_loader.cpp
  image_diff.cpp
  light_uniforms.cpp
  gltf/accessors.cpp
  gltf/budget.cpp
  gltf/common.cpp
  gltf/container.cpp
  gltf/conversion.cpp
  gltf/file_access.cpp
  gltf/image_codecs.cpp
  gltf/image_decoding.cpp
  gltf/lights.cpp
  gltf/primitive_conversion.cpp
  gltf/raw_json.cpp
  gltf/validation.cpp
  gltf/validation_data.cpp
  gltf/validation_values.cpp
  gltf/load_context.cpp
  gltf/two_threads.cpp
  gltf/validation_structure.cpp
  normal_disagreement.cpp
  normal_use.cpp
  normals.cpp
  normals/accumulate.cpp
  normals/arrow_lines.cpp
  normals/local_frame.cpp
  normals/parallel.cpp
  normals/shaded_mesh.cpp
  normals/weld.cpp
  offscreen.cpp
  png_io.cpp
  prepared_streams.cpp
  relight.cpp
  renderer.cpp
  renderer_gpu.cpp
  renderer_overlays.cpp
  scene.cpp
  quote.cpp
  reference_surfaces.cpp
  reference_surfaces_hit.cpp
  scene_source.cpp
  settings.cpp
  settings_schema.cpp
  shader_program.cpp
  sweep.cpp
  sweep_render.cpp
  tiled_output.cpp
)
target_include_directories(lightlab_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(lightlab_render PUBLIC LIGHTLAB_VERSION="${PROJECT_VERSION}")
# Lets the library, and only the library, include the headers of its loader's steps (render/gltf/).
target_compile_definitions(lightlab_render PRIVATE LIGHTLAB_RENDER_INTERNAL)
target_link_libraries(lightlab_render
  PUBLIC glm::glm Threads::Threads
  PRIVATE lightlab_warnings lightlab_shaders lightlab_assets TinyGLTF::TinyGLTF PNG::PNG JPEG::JPEG
          nlohmann_json::nlohmann_json PkgConfig::STB)

# Big allocations on huge pages (huge_pages.cpp): an object library, so that each executable that links
# it really gets its replacement operator new.
add_library(lightlab_huge_pages OBJECT huge_pages.cpp)
target_link_libraries(lightlab_huge_pages PRIVATE lightlab_warnings)

# The accuracy report names the commit it measured: git describe at every build (the header changes, and
# accuracy_report.cpp recompiles, only when the description does), or "unknown" outside a checkout.
add_custom_target(lightlab_git_describe
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/generated/lightlab_git_describe.hpp
          -P ${PROJECT_SOURCE_DIR}/cmake/GitDescribe.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/generated/lightlab_git_describe.hpp
  COMMENT "git describe")
add_dependencies(lightlab_render lightlab_git_describe)
target_include_directories(lightlab_render PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
