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
else()
  # Missing tools fail the test rather than skip it: a GUI test that did not run has not passed.
  message(WARNING "editor_gui_test cannot run: it needs python3, Xvfb, xdotool and ImageMagick's import "
                  "(scripts/lightlab.sh installs them)")
  add_test(NAME editor_gui_test COMMAND ${CMAKE_COMMAND} -E false)
endif()
