# The render library: no window, no UI. It links no GL provider either: each executable links exactly
# one (libOSMesa headless, libGL in the editor), which resolves the core-profile prototypes.
add_library(lightlab_render STATIC
  accuracy.cpp
  accuracy_renders.cpp
  atomic_file.cpp
  builtin_models.cpp
  camera.cpp
  default_light.cpp
  gltf_export.cpp
  gltf_loader.cpp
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
  gltf/validation_structure.cpp
  normals.cpp
  normals/accumulate.cpp
  normals/arrow_lines.cpp
  normals/local_frame.cpp
  normals/parallel.cpp
  normals/shaded_mesh.cpp
  normals/weld.cpp
  offscreen.cpp
  png_io.cpp
  renderer.cpp
  scene.cpp
  quote.cpp
  scene_source.cpp
  settings.cpp
  settings_schema.cpp
  shader_program.cpp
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
