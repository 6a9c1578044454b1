# The editor library: what the editor does that needs no window. GL is allowed; GLFW and ImGui are not
# (the target links neither, so such an include fails to build). The editor, lightlab-render (its
# second-thread load) and the tests link it.
add_library(lightlab_editor STATIC
  accuracy_request.cpp
  arcball.cpp
  background_load.cpp
  document.cpp
  edit_state.cpp
  editor_files.cpp
  error_map.cpp
  error_map_view.cpp
  light_sweep.cpp
  orbit_camera.cpp
  presets.cpp
  probe.cpp
  probe_locator.cpp
  probe_pins.cpp
  session_recovery.cpp
  split_renderer.cpp
  split_view.cpp
  viewport_view.cpp
)
target_include_directories(lightlab_editor PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lightlab_editor
  PUBLIC lightlab_render
  PRIVATE lightlab_warnings lightlab_shaders lightlab_assets nlohmann_json::nlohmann_json)
