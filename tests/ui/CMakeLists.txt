# Unit tests of the editor's pure logic (no window, no GL): commands, viewport input, edit state and undo,
# arcball, orbit camera, naming, probe.
add_executable(ui_logic_test
  accuracy_panel_test.cpp
  annotate_test.cpp
  pareto_plot_test.cpp
  error_map_test.cpp
  arcball_test.cpp
  background_load_test.cpp
  commands_test.cpp
  edit_state_test.cpp
  input_trickle_test.cpp
  editor_files_test.cpp
  gizmo_ring_test.cpp
  file_listing_test.cpp
  orbit_camera_test.cpp
  presets_test.cpp
  probe_locator_test.cpp
  probe_test.cpp
  probe_pins_test.cpp
  session_recovery_test.cpp
  ui_scale_test.cpp
  split_view_test.cpp
  undo_history_test.cpp
  viewport_input_test.cpp
  widget_ids_test.cpp
)
# The widget-ID check reads the sources that lay the windows out.
target_compile_definitions(ui_logic_test PRIVATE LIGHTLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(ui_logic_test PRIVATE lightlab_ui GTest::gtest_main lightlab_warnings)
gtest_discover_tests(ui_logic_test DISCOVERY_TIMEOUT 60)
