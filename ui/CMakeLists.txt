# The editor's UI: ImGui panels, dialogs, the menu bar and the viewport gizmo, plus the command table behind
# keys, menus and help and the viewport input over plain events. Issues no GL calls of its own and
# includes nothing of app/; the state it draws lives in the editor library (editor/).
add_library(lightlab_ui STATIC
  accuracy_panel.cpp
  annotate.cpp
  pareto_plot.cpp
  commands.cpp
  dialogs.cpp
  file_browser.cpp
  file_listing.cpp
  frame_stats.cpp
  gizmo.cpp
  input_trickle.cpp
  legends.cpp
  panels.cpp
  setting_controls.cpp
  probe_panel.cpp
  ui_map.cpp
  ui_scale.cpp
  viewport_input.cpp
)
target_include_directories(lightlab_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lightlab_ui
  PUBLIC lightlab_editor PkgConfig::IMGUI glfw
  PRIVATE lightlab_warnings nlohmann_json::nlohmann_json lightlab_assets)
