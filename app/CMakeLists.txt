find_package(CLI11 REQUIRED)

add_executable(lightlab-render render_main.cpp settings_options.cpp)
target_link_libraries(lightlab-render PRIVATE lightlab_editor lightlab_huge_pages lightlab_headless CLI11::CLI11 lightlab_warnings)

if(LIGHTLAB_BUILD_EDITOR)
  add_executable(lightlab editor_main.cpp editor_window.cpp editor_app.cpp editor_actions.cpp editor_view.cpp
                          viewport_pane.cpp split_pane.cpp accuracy_pane.cpp lessons_pane.cpp accuracy_worker.cpp)
  target_link_libraries(lightlab PRIVATE lightlab_ui lightlab_editor lightlab_huge_pages glfw OpenGL::GL CLI11::CLI11 lightlab_warnings)
endif()
