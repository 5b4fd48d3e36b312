# Studio tests. Unit tests of the parts without a window (scene document, workers, curve
# edits) run everywhere; the GUI tests run the real fsot-studio window under the display in
# DISPLAY (Xvfb in CI) and skip, saying so, when there is none.
file(GLOB FSOT_STUDIO_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(fsot_studio_tests ${FSOT_STUDIO_TEST_SOURCES})
target_link_libraries(fsot_studio_tests PRIVATE fsot_studio)
if(Catch2_VERSION VERSION_GREATER_EQUAL 3)
  target_link_libraries(fsot_studio_tests PRIVATE Catch2::Catch2WithMain)
  target_compile_definitions(fsot_studio_tests PRIVATE FSOT_CATCH3=1)
else()
  target_sources(fsot_studio_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/catch_main.cpp)
  target_link_libraries(fsot_studio_tests PRIVATE Catch2::Catch2)
endif()
if(TARGET fsot_egl)
  # Tests of the app's commands run on a StudioContext in an offscreen EGL context.
  target_compile_definitions(fsot_studio_tests PRIVATE FSOT_HAVE_EGL=1)
endif()
# The studio's stippling scenes are compared with what `fsot stipple` writes.
target_compile_definitions(fsot_studio_tests PRIVATE FSOT_CLI="$<TARGET_FILE:fsot>")
add_dependencies(fsot_studio_tests fsot)
catch_discover_tests(fsot_studio_tests TEST_PREFIX "studio: ")

# Reads screenshots and layout files for the GUI tests (stb_image comes with ImGui's libstb).
add_executable(fsot_gui_check gui_check.cpp)
target_link_libraries(fsot_gui_check PRIVATE fsot_core PkgConfig::IMGUI)

set(GUI_RUN ${CMAKE_CURRENT_SOURCE_DIR}/run_gui_test.sh)
set(GUI_WORK ${CMAKE_CURRENT_BINARY_DIR}/work)
function(fsot_gui_test name script)
  add_test(NAME "gui: ${name}"
           COMMAND ${GUI_RUN} ${CMAKE_CURRENT_SOURCE_DIR}/${script} $<TARGET_FILE:fsot-studio>
                   $<TARGET_FILE:fsot_gui_check> ${GUI_WORK}/${name})
  # 77: no display (or no xdotool): reported as skipped, not passed. One window at a time:
  # the tests share the display, and xdotool's pointer must not land on another test's window.
  set_tests_properties("gui: ${name}" PROPERTIES SKIP_RETURN_CODE 77 RESOURCE_LOCK display TIMEOUT 120)
endfunction()
fsot_gui_test(screenshot test_screenshot.sh)
fsot_gui_test(curve_drag_and_save test_curve_drag.sh)
fsot_gui_test(bad_files_keep_running test_bad_files.sh)

# Every widget the studio records, clicked on every scene in assets/scenes (the presets' JSON
# copies among them) and on a preset opened by name, the app alive after each click
# (tools/studio-sanitize runs the same walk on a sanitizer build). The preset's walk is the full
# one; the scenes' walks leave out what is the same on every scene (--scene-specific: dialogs'
# controls, the Presets menu's items). Each walk has a display of its own (run_click_test.sh),
# so they run side by side; COST starts these longest tests first.
find_package(Python3 COMPONENTS Interpreter QUIET)
if(Python3_Interpreter_FOUND)
  set(CLICK_SCENES "--preset three-class")
  file(GLOB FSOT_EXAMPLE_SCENES ${PROJECT_SOURCE_DIR}/assets/scenes/*.json)
  foreach(f ${FSOT_EXAMPLE_SCENES})
    list(APPEND CLICK_SCENES "--scene-specific --scene ${f}")
  endforeach()
  foreach(s ${CLICK_SCENES})
    string(REGEX REPLACE ".*[ /]" "" name "${s}")
    string(REGEX REPLACE "\\.json$" "" name "${name}")
    if(s MATCHES "^--preset")
      set(name "preset-${name}")
    endif()
    separate_arguments(args UNIX_COMMAND "${s}")
    add_test(NAME "gui: click_every_widget ${name}"
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_click_test.sh
                     ${CMAKE_CURRENT_SOURCE_DIR}/click_every_widget.py $<TARGET_FILE:fsot-studio>
                     ${GUI_WORK}/click/${name} ${args})
    set_tests_properties("gui: click_every_widget ${name}" PROPERTIES
                         SKIP_RETURN_CODE 77 TIMEOUT 900 COST 1000)
  endforeach()
endif()

# The offscreen (EGL) mode needs no display, so it runs without the display gate.
if(TARGET fsot_egl)
  add_test(NAME "gui: offscreen_screenshot"
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_offscreen.sh $<TARGET_FILE:fsot-studio>
                   $<TARGET_FILE:fsot_gui_check> ${GUI_WORK}/offscreen)
  set_tests_properties("gui: offscreen_screenshot" PROPERTIES TIMEOUT 120)
endif()
