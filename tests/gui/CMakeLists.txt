# The GUI test: the real editor under Xvfb, driven with xdotool (needs xvfb, xdotool, imagemagick).
find_package(Python3 COMPONENTS Interpreter)
find_program(XVFB_EXECUTABLE Xvfb)
find_program(XDOTOOL_EXECUTABLE xdotool)
find_program(IMPORT_EXECUTABLE import)
if(Python3_Interpreter_FOUND AND XVFB_EXECUTABLE AND XDOTOOL_EXECUTABLE AND IMPORT_EXECUTABLE)
  add_test(NAME editor_gui_test
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/editor_gui_test.py $<TARGET_FILE:lightlab>
                   ${CMAKE_CURRENT_BINARY_DIR}/output)
  set_tests_properties(editor_gui_test PROPERTIES TIMEOUT 180 LABELS gui)
  # Machine-speed input, every combo, a seeded 60 s monkey, crash recovery, what frames draw and the
  # threaded load (gui_harness.py is shared).
  # Timeouts leave room for the sanitizer build, several times slower; the two long ones take turns.
  foreach(test typing combo monkey recovery frames browser accuracy lessons)
    set(extra)
    if(test STREQUAL "accuracy")  # compares the window's figures with lightlab-render --accuracy
      set(extra $<TARGET_FILE:lightlab-render>)
    endif()
    add_test(NAME editor_${test}_test
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/editor_${test}_test.py $<TARGET_FILE:lightlab>
                     ${CMAKE_CURRENT_BINARY_DIR}/output_${test} ${extra})
    set_tests_properties(editor_${test}_test PROPERTIES TIMEOUT 600 LABELS gui)
  endforeach()
  set_tests_properties(editor_typing_test editor_monkey_test editor_frames_test PROPERTIES RESOURCE_LOCK lightlab_gui_heavy)
else()
  # Missing tools fail the test rather than skip it: a GUI test that did not run has not passed.
  message(WARNING "editor_gui_test cannot run: it needs python3, Xvfb, xdotool and ImageMagick's import "
                  "(scripts/lightlab.sh installs them)")
  foreach(test gui typing combo monkey recovery frames browser accuracy lessons)
    add_test(NAME editor_${test}_test COMMAND ${CMAKE_COMMAND} -E false)
  endforeach()
endif()
