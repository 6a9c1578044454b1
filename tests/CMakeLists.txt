find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
include(GoogleTest)

# Test data outside the repository: the shared glTF corpus, by default beside the checkout. Where it is
# missing the corpus-driven tests report themselves skipped, naming the folder.
get_filename_component(lightlab_default_corpus ${PROJECT_SOURCE_DIR}/../shared/corpus ABSOLUTE)
set(LIGHTLAB_CORPUS_DIR ${lightlab_default_corpus} CACHE PATH "The shared glTF corpus (valid/, invalid/, real/)")

# lightlab_test(NAME [GL] SOURCES...): a GoogleTest executable registered with CTest. GL tests run
# headless on OSMesa and link it as their one GL provider.
function(lightlab_test name)
  cmake_parse_arguments(T "GL" "" "" ${ARGN})
  add_executable(${name} ${T_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE lightlab_editor lightlab_huge_pages GTest::gtest_main lightlab_warnings)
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

# The lessons headless: presets and the split view's composition (editor/), without ImGui or a window.
lightlab_test(lessons_gl_test GL lessons/lessons_gl_test.cpp)
target_link_libraries(lessons_gl_test PRIVATE lightlab_assets nlohmann_json::nlohmann_json)

# lightlab-render as a user runs it (exit codes, error lines, reproducing a shot from its PNG), then on
# the corpus's invalid files; that part exits 77 (skipped) where the corpus is missing.
add_test(NAME cli.lightlab_render
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_test.sh $<TARGET_FILE:lightlab-render>
                 ${CMAKE_CURRENT_BINARY_DIR}/cli_work)
add_test(NAME cli.lightlab_render_corpus
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_corpus_test.sh $<TARGET_FILE:lightlab-render>
                 ${LIGHTLAB_CORPUS_DIR} ${CMAKE_CURRENT_BINARY_DIR}/cli_corpus_work)
set_tests_properties(cli.lightlab_render_corpus PROPERTIES SKIP_RETURN_CODE 77)
# --sweep FROM:TO:N: the frames, the sheet and the usage errors.
add_test(NAME cli.lightlab_render_sweep
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/sweep_cli_test.sh $<TARGET_FILE:lightlab-render>
                 ${CMAKE_CURRENT_BINARY_DIR}/cli_sweep_work)

# The glTF export read back by real clients (three.js's GLTFLoader in Node, the Khronos glTF-Validator),
# npm-installed once into the build tree. Node.js and npm are in scripts/lightlab.sh's set-up: without them,
# or when the install fails, the test fails rather than skips.
add_test(NAME export.gltf_clients
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/export/export_client_test.sh $<TARGET_FILE:lightlab-render>
                 ${CMAKE_CURRENT_BINARY_DIR}/export_work ${CMAKE_CURRENT_BINARY_DIR}/npm_cache)
set_tests_properties(export.gltf_clients PROPERTIES TIMEOUT 600)

find_package(Python3 COMPONENTS Interpreter REQUIRED)
# The layout rules (include directions, no include cycle, file and function lengths) on the source tree.
add_test(NAME layout.rules COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/layout/check_layout.py
                                     ${PROJECT_SOURCE_DIR})

# Every lightlab-render option by its effect on the pixels, against pictures worked out in Python from the
# definitions (tests/cli/expected_picture.py); --accuracy and --accuracy-report's files, the report run twice.
add_test(NAME cli.lightlab_render_flags
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli/flags_cli_test.py
                 $<TARGET_FILE:lightlab-render> ${CMAKE_CURRENT_BINARY_DIR}/cli_flags_work)
add_test(NAME cli.lightlab_render_accuracy
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli/accuracy_cli_test.py
                 $<TARGET_FILE:lightlab-render> ${CMAKE_CURRENT_BINARY_DIR}/cli_accuracy_work)
set_tests_properties(cli.lightlab_render_flags cli.lightlab_render_accuracy PROPERTIES TIMEOUT 1800)

# The test command's stage summary on JUnit reports CTest itself writes: skips, tests not run, failures and
# a run of no test told apart, and the stage failing on the last three.
add_test(NAME stages.ctest_summary
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/ctest_summary_test.py ${CMAKE_COMMAND}
                 ${CMAKE_CTEST_COMMAND} ${CMAKE_CURRENT_BINARY_DIR}/ctest_summary_work)

# Hostile and extreme input, one test a family (tests/hostile/families/*.py), each writing its own
# fixtures; with the editor built, the cases that ask for it are opened in the editor under Xvfb too.
file(GLOB hostile_families CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/hostile/families/*.py)
foreach(family_file IN LISTS hostile_families)
  get_filename_component(family ${family_file} NAME_WE)
  # Under the sanitizers only the families that parse hostile bytes: the others measure time, memory and
  # scale, which AddressSanitizer's own overhead distorts, and run in the plain build.
  if(LIGHTLAB_SANITIZE AND family MATCHES "budget|scale|usage|writes")
    continue()
  endif()
  set(editor_args)
  if(LIGHTLAB_BUILD_EDITOR)
    set(editor_args --editor $<TARGET_FILE:lightlab>)
  endif()
  if(LIGHTLAB_SANITIZE)
    list(APPEND editor_args --sanitized)
  endif()
  add_test(NAME hostile.${family}
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/hostile/hostile_test.py
                   $<TARGET_FILE:lightlab-render> ${CMAKE_CURRENT_BINARY_DIR}/hostile_work --family ${family}
                   ${editor_args})
  set_tests_properties(hostile.${family} PROPERTIES TIMEOUT 900 LABELS hostile)
endforeach()

add_subdirectory(bench)
if(LIGHTLAB_BUILD_EDITOR)
  add_subdirectory(ui)
  add_subdirectory(gui)
endif()
