# The headless GL context (OSMesa, core profile) used by the tests and lightlab-render.
add_library(lightlab_headless STATIC headless_context.cpp)
target_include_directories(lightlab_headless PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lightlab_headless PUBLIC lightlab_render PkgConfig::OSMESA PRIVATE lightlab_warnings)
