# Unit tests: tests/**/*_test.cpp and each node family's nodes/<family>/*_test.cpp, in one
# doctest binary; every TEST_CASE becomes a ctest test. CLI tests run the mgr binary.
file(GLOB_RECURSE MGR_TEST_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_SOURCE_DIR}/tests/*_test.cpp ${CMAKE_SOURCE_DIR}/nodes/*_test.cpp)

add_executable(mgr_tests support/main.cpp support/harness.cpp support/dicom_series.cpp support/gl_harness.cpp
  ${MGR_TEST_SOURCES})
target_link_libraries(mgr_tests PRIVATE mgr_core doctest::doctest)
# The tests' own code (set-up and assertions; what they test is mgr_core, optimized) at -O1 with
# line tables only: half the compile time of -O2 -g, and stack traces keep their lines.
target_compile_options(mgr_tests PRIVATE $<$<CONFIG:RelWithDebInfo,Release>:-O1 -g1>)
# The same precompiled headers as mgr_core's, with doctest; main.cpp includes doctest itself, to
# implement it.
target_precompile_headers(mgr_tests PRIVATE ${MGR_PRECOMPILED} <doctest/doctest.h>)
set_source_files_properties(support/main.cpp PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
target_compile_definitions(mgr_tests PRIVATE
  MGR_TEST_DIR="${CMAKE_SOURCE_DIR}/tests"
  MGR_DATA_DIR="${CMAKE_SOURCE_DIR}/data"
  MGR_BINARY="$<TARGET_FILE:mgr>")
add_dependencies(mgr_tests mgr)

include(doctest)
doctest_discover_tests(mgr_tests WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
# The golden test renders every scene (a minute; three under the sanitizers): it starts first,
# with the other long tests, instead of last and alone. Its name is known only once ctest has
# read the discovered tests, hence a file ctest includes after them.
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/long_tests.cmake
  "set_tests_properties([==[golden: every scene renders as its golden image, and none is blank]==] PROPERTIES COST 4000)\n")
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_BINARY_DIR}/long_tests.cmake)

# The bad-scene corpus: every file must fail with its expected line and message, exit 2.
add_test(NAME cli.bad_scene_corpus
  COMMAND ${CMAKE_SOURCE_DIR}/tests/scenes/run_bad_corpus.sh $<TARGET_FILE:mgr>
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
# Every scene in scenes/ validates (the CT-head scene needs tools/fetch-data.sh first).
add_test(NAME cli.validate_scenes
  COMMAND sh -c "$<TARGET_FILE:mgr> validate scenes/*.yaml"
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
# A real registration: elastix's field pulls the empty-bladder pelvis towards the full one.
add_test(NAME cli.registration_elastix
  COMMAND ${CMAKE_SOURCE_DIR}/tools/register-pelvis.sh ${CMAKE_BINARY_DIR}/registration $<TARGET_FILE:mgr> --check
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
# A real window (GLFW on Xvfb) draws what the headless context draws.
add_test(NAME cli.render_window
  COMMAND ${CMAKE_SOURCE_DIR}/tests/cli/window_test.sh $<TARGET_FILE:mgr>
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
# The viewer in a real window: --frames/--screenshot, and a scripted session of file edits.
add_test(NAME cli.viewer_session
  COMMAND ${CMAKE_SOURCE_DIR}/tests/cli/viewer_test.sh $<TARGET_FILE:mgr>
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
# A four-up layout: dragging in a slice view moves its plane in the 3D view too.
add_test(NAME cli.viewer_slices
  COMMAND ${CMAKE_SOURCE_DIR}/tests/cli/viewer_slices_test.sh $<TARGET_FILE:mgr>
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
# `mgr view VOLUME` opens a default four-up scene.
add_test(NAME cli.viewer_volume
  COMMAND ${CMAKE_SOURCE_DIR}/tests/cli/viewer_volume_test.sh $<TARGET_FILE:mgr>
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
# Ctrl + drag and Ctrl + wheel move and scale a flashlight; the saved scene has its new place.
add_test(NAME cli.viewer_flashlight
  COMMAND ${CMAKE_SOURCE_DIR}/tests/cli/viewer_flashlight_test.sh $<TARGET_FILE:mgr>
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
# The panels beside the picture, and the moved camera saved into the scene in place.
# Named cameras and camera paths in the viewer: what it shows is what mgr render draws.
add_test(NAME cli.viewer_cameras
  COMMAND ${CMAKE_SOURCE_DIR}/tests/cli/viewer_cameras_test.sh $<TARGET_FILE:mgr>
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
add_test(NAME cli.viewer_layout
  COMMAND ${CMAKE_SOURCE_DIR}/tests/cli/viewer_layout_test.sh $<TARGET_FILE:mgr>
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
# The slice layouts around any scene's view: four-up, one slice, a drag, back, nothing saved.
add_test(NAME cli.viewer_slice_layouts
  COMMAND ${CMAKE_SOURCE_DIR}/tests/cli/viewer_slice_layouts_test.sh $<TARGET_FILE:mgr>
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
# The same with a surface layer: the window matches the render, a surface fragment edit reloads.
add_test(NAME cli.viewer_surfaces
  COMMAND ${CMAKE_SOURCE_DIR}/tests/cli/viewer_surfaces_test.sh $<TARGET_FILE:mgr>
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})

# The longest tests start first (ctest --parallel orders by COST where it has no timings of its
# own, as on a fresh CI machine): the corpus ran last and alone otherwise, for 2 minutes here
# and 4 under the sanitizers.
set_tests_properties(cli.bad_scene_corpus PROPERTIES COST 10000)
set_tests_properties(cli.registration_elastix PROPERTIES COST 5000)
set_tests_properties(cli.viewer_session cli.viewer_slices cli.viewer_volume cli.viewer_flashlight cli.viewer_cameras
  cli.viewer_layout cli.viewer_slice_layouts cli.viewer_surfaces PROPERTIES COST 1000)
