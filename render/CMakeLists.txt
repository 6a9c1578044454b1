# The render library: no window, no UI. It links no GL provider either: each executable links exactly
# one (libOSMesa headless, libGL in the editor), which resolves the core-profile prototypes.
add_library(lightlab_render STATIC
  accuracy.cpp
  builtin_models.cpp
  camera.cpp
  gltf_export.cpp
  gltf_loader.cpp
  normals.cpp
  normals/accumulate.cpp
  normals/arrow_lines.cpp
  normals/parallel.cpp
  normals/shaded_mesh.cpp
  normals/weld.cpp
  offscreen.cpp
  png_io.cpp
  renderer.cpp
  scene.cpp
  settings.cpp
  shader_program.cpp
)
target_include_directories(lightlab_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(lightlab_render PUBLIC LIGHTLAB_VERSION="${PROJECT_VERSION}")
target_link_libraries(lightlab_render
  PUBLIC glm::glm Threads::Threads
  PRIVATE lightlab_warnings lightlab_shaders lightlab_assets TinyGLTF::TinyGLTF PNG::PNG
          nlohmann_json::nlohmann_json PkgConfig::STB)
