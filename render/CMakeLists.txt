# The render library: no window, no UI. It links no GL provider either: each executable links exactly
# one (libOSMesa headless, libGL in the editor), which resolves the core-profile prototypes.
add_library(lightlab_render STATIC
  # base/: errors, messages' quoting, atomic files
  base/atomic_file.cpp
  base/json_bounds.cpp
  base/quote.cpp
  # scene/: the scene, its sources, built-ins, the light it starts with
  scene/builtin_models.cpp
  scene/default_light.cpp
  scene/load_budget.cpp
  scene/scene.cpp
  scene/scene_source.cpp
  # gltf/: glTF in (read, check, validate, convert) and out (export)
  gltf/accessors.cpp
  gltf/budget.cpp
  gltf/buffer_lengths.cpp
  gltf/common.cpp
  gltf/container.cpp
  gltf/conversion.cpp
  gltf/file_access.cpp
  gltf/gltf_export.cpp
  gltf/gltf_loader.cpp
  gltf/image_codecs.cpp
  gltf/image_decoding.cpp
  gltf/lights.cpp
  gltf/load_context.cpp
  gltf/primitive_conversion.cpp
  gltf/raw_json.cpp
  gltf/two_threads.cpp
  gltf/validation.cpp
  gltf/validation_data.cpp
  gltf/validation_structure.cpp
  gltf/validation_values.cpp
  # settings/: the settings and their schema
  settings/settings.cpp
  settings/settings_schema.cpp
  # normals/: face and vertex normals, weights, weld, creases, arrows
  normals/accumulate.cpp
  normals/arrow_lines.cpp
  normals/local_frame.cpp
  normals/normal_disagreement.cpp
  normals/normal_use.cpp
  normals/normals.cpp
  normals/parallel.cpp
  normals/shaded_mesh.cpp
  normals/weld.cpp
  # gl/: GL objects, targets, shader programs
  gl/gl_census.cpp
  gl/offscreen.cpp
  gl/shader_program.cpp
  # renderer/: the renderer: streams, uploads, draws, overlays, the camera
  renderer/camera.cpp
  renderer/light_uniforms.cpp
  renderer/prepared_streams.cpp
  renderer/renderer.cpp
  renderer/renderer_gpu.cpp
  renderer/renderer_overlays.cpp
  # relight/: the relight pass over the cached targets
  relight/relight.cpp
  # image/: pictures out: PNG, tiles, sweeps, image differences
  image/image_diff.cpp
  image/png_io.cpp
  image/sweep.cpp
  image/sweep_render.cpp
  image/tiled_output.cpp
  # accuracy/: the accuracy measurements, exact surfaces and the report
  accuracy/accuracy.cpp
  accuracy/accuracy_exact.cpp
  accuracy/accuracy_names.cpp
  accuracy/accuracy_normals.cpp
  accuracy/accuracy_renders.cpp
  accuracy/accuracy_report.cpp
  accuracy/accuracy_report_svg.cpp
  accuracy/reference_surfaces.cpp
  accuracy/reference_surfaces_hit.cpp
)
# Headers are included by their bare names from every stage's folder; a folder's own steps (gltf/...)
# keep their folder in the name.
target_include_directories(lightlab_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
  ${CMAKE_CURRENT_SOURCE_DIR}/accuracy
  ${CMAKE_CURRENT_SOURCE_DIR}/base
  ${CMAKE_CURRENT_SOURCE_DIR}/gl
  ${CMAKE_CURRENT_SOURCE_DIR}/gltf
  ${CMAKE_CURRENT_SOURCE_DIR}/image
  ${CMAKE_CURRENT_SOURCE_DIR}/normals
  ${CMAKE_CURRENT_SOURCE_DIR}/relight
  ${CMAKE_CURRENT_SOURCE_DIR}/renderer
  ${CMAKE_CURRENT_SOURCE_DIR}/scene
  ${CMAKE_CURRENT_SOURCE_DIR}/settings
)
target_compile_definitions(lightlab_render PUBLIC LIGHTLAB_VERSION="${PROJECT_VERSION}")
# Lets the library, and only the library, include the headers of its loader's steps (render/gltf/).
target_compile_definitions(lightlab_render PRIVATE LIGHTLAB_RENDER_INTERNAL)
target_link_libraries(lightlab_render
  PUBLIC glm::glm Threads::Threads
  PRIVATE lightlab_warnings lightlab_shaders lightlab_assets TinyGLTF::TinyGLTF PNG::PNG JPEG::JPEG
          nlohmann_json::nlohmann_json PkgConfig::STB)

# Big allocations on huge pages (huge_pages.cpp): an object library, so that each executable that links
# it really gets its replacement operator new.
add_library(lightlab_huge_pages OBJECT base/huge_pages.cpp)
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
