# The editor's UI: ImGui panels, dialogs, the menu bar and the viewport gizmo, plus the pure logic behind
# them (the command table, viewport input, edit state and undo, arcball, orbit camera, picking, file
# naming). Issues no GL calls of its own and includes nothing of app/.
add_library(lightlab_ui STATIC
  accuracy_panel.cpp
  annotate.cpp
  pareto_plot.cpp
  arcball.cpp
  commands.cpp
  dialogs.cpp
  edit_state.cpp
  editor_files.cpp
  file_browser.cpp
  file_listing.cpp
  frame_stats.cpp
  probe_locator.cpp
  error_map.cpp
  gizmo.cpp
  input_trickle.cpp
  legends.cpp
  light_sweep.cpp
  orbit_camera.cpp
  panels.cpp
  presets.cpp
  probe.cpp
  probe_panel.cpp
  probe_pins.cpp
  session_recovery.cpp
  split_view.cpp
  ui_map.cpp
  ui_scale.cpp
  viewport_input.cpp
)
target_include_directories(lightlab_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lightlab_ui
  PUBLIC lightlab_render PkgConfig::IMGUI glfw
  PRIVATE lightlab_warnings nlohmann_json::nlohmann_json lightlab_assets)
