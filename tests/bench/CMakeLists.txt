# Benchmarks (Google Benchmark). Each compares against a peer or floor measured in the same run.
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(src IN LISTS bench_sources)
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE lightlab_render lightlab_huge_pages benchmark::benchmark lightlab_warnings)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  if(name STREQUAL "render_gl_bench")
    target_link_libraries(${name} PRIVATE lightlab_shaders)  # the raw draw uses the same shader sources
  endif()
  if(name MATCHES "_gl_bench$")
    target_link_libraries(${name} PRIVATE lightlab_headless)
  endif()
endforeach()

# The floor program lightlab-render is timed against (see render_floor.cpp).
add_executable(render_floor render_floor.cpp)
target_link_libraries(render_floor PRIVATE TinyGLTF::TinyGLTF PkgConfig::OSMESA PNG::PNG glm::glm)
target_compile_definitions(process_bench PRIVATE RENDER_FLOOR="$<TARGET_FILE:render_floor>"
                                                 LIGHTLAB_RENDER="$<TARGET_FILE:lightlab-render>")
add_dependencies(process_bench render_floor lightlab-render)

# The benchmarks' smoke run (bench_smoke.py, a stage of the test command) on stand-in programs: it fails
# when a benchmark is missing, fails, reports an error or a ratio that is not positive, and on no benchmark.
add_test(NAME stages.bench_smoke
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/bench_smoke_test.py
                 ${CMAKE_CURRENT_BINARY_DIR}/bench_smoke_work)
