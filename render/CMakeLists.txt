# The render library: no window, no UI. It links no GL provider either: each executable links exactly
# one (libOSMesa headless, libGL in the editor), which resolves the core-profile prototypes.
add_library(lightlab_render STATIC
  accuracy.cpp
  accuracy_exact.cpp
  accuracy_normals.cpp
  accuracy_renders.cpp
  accuracy_report.cpp
  accuracy_report_svg.cpp
  atomic_file.cpp
  builtin_models.cpp
  camera.cpp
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
  reference_surfaces.cpp
  reference_surfaces_hit.cpp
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

# The accuracy report names the commit it measured: git describe when configured (ccache keeps rebuilds
# cheap), or "unknown" outside a checkout.
find_package(Git QUIET)
set(lightlab_git_describe "unknown")
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} describe --always --dirty --tags
                  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} OUTPUT_VARIABLE lightlab_git_out
                  RESULT_VARIABLE lightlab_git_rc OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(lightlab_git_rc EQUAL 0 AND lightlab_git_out)
    set(lightlab_git_describe "${lightlab_git_out}")
  endif()
endif()
set_source_files_properties(accuracy_report.cpp PROPERTIES
                            COMPILE_DEFINITIONS "LIGHTLAB_GIT_DESCRIBE=\"${lightlab_git_describe}\"")
