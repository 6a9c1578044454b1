find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
include(GoogleTest)

# Test data outside the repository: the shared glTF corpus beside the checkout.
get_filename_component(LIGHTLAB_CORPUS_DIR ${PROJECT_SOURCE_DIR}/../shared/corpus ABSOLUTE)

# lightlab_test(NAME [GL] SOURCES...): a GoogleTest executable registered with CTest. GL tests run
# headless on OSMesa and link it as their one GL provider.
function(lightlab_test name)
  cmake_parse_arguments(T "GL" "" "" ${ARGN})
  add_executable(${name} ${T_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE lightlab_render GTest::gtest_main lightlab_warnings)
  if(T_GL)
    target_link_libraries(${name} PRIVATE lightlab_headless)
  endif()
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    LIGHTLAB_CORPUS_DIR="${LIGHTLAB_CORPUS_DIR}"
    LIGHTLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    LIGHTLAB_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden"
    LIGHTLAB_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/output")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

file(GLOB unit_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(src IN LISTS unit_tests)
  get_filename_component(name ${src} NAME_WE)
  if(name MATCHES "_gl_test$")
    lightlab_test(${name} GL ${src})
  else()
    lightlab_test(${name} ${src})
  endif()
endforeach()

# lightlab-render as a user runs it (exit codes, error lines, reproducing a shot from its PNG).
add_test(NAME cli.lightlab_render
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_test.sh $<TARGET_FILE:lightlab-render> ${LIGHTLAB_CORPUS_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/cli_work)

add_subdirectory(bench)
if(LIGHTLAB_BUILD_EDITOR)
  add_subdirectory(ui)
  add_subdirectory(gui)
endif()
