find_package(GTest REQUIRED)
include(GoogleTest)

set(PLUSH_SAMPLES_DIR "${PROJECT_SOURCE_DIR}/data/samples" CACHE PATH "Directory of the sample meshes (run.sh unpacks them here)")
set(PLUSH_TEST_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/data")

# Shapes made in code (icosphere, ellipsoid, capsule, star, torus).
add_library(plushshapes STATIC support/Shapes.cpp support/PartLabels.cpp)
target_include_directories(plushshapes PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(plushshapes PUBLIC plushcore)

# The independent pattern.json checker (reads only the JSON and the input mesh).
add_library(plushpatterncheck STATIC support/PatternCheck.cpp support/PatternTopology.cpp support/PatternSheets.cpp
  support/PatternSeams.cpp support/PatternGeometry.cpp)
target_include_directories(plushpatterncheck PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(plushpatterncheck PUBLIC plushcore nlohmann_json::nlohmann_json)
add_executable(check_pattern support/check_pattern_main.cpp)
target_link_libraries(check_pattern PRIVATE plushpatterncheck)
target_compile_definitions(check_pattern PRIVATE PLUSH_VERSION="${PROJECT_VERSION}")

add_executable(unit_tests
  unit/test_readers.cpp
  unit/test_check.cpp
  unit/test_curvature.cpp
  unit/test_conformal_factor.cpp
  unit/test_skeleton.cpp
  unit/test_edge_weights.cpp
  unit/test_parameters.cpp
  unit/test_samples.cpp
  unit/test_flatten.cpp
  unit/test_arap.cpp
  unit/test_seams.cpp
  unit/test_pattern_check.cpp
  unit/test_segmentation.cpp
  unit/test_allowance.cpp
  unit/test_straighten.cpp
  unit/test_centre_seams.cpp
  unit/test_symmetric_surface.cpp
  unit/test_pattern_writers.cpp
  unit/test_layout.cpp
  unit/test_seam_edits.cpp
  unit/test_toy.cpp
  unit/test_refine_segmentation.cpp
  unit/test_part_sides.cpp
  unit/test_componentize.cpp
  unit/test_edit_part.cpp
  unit/test_spherical_map.cpp
  unit/test_templates.cpp
  unit/test_mass_spring.cpp
  unit/test_joint_closing.cpp
  unit/test_maker_metrics.cpp
  unit/test_alpha_wrap.cpp
  unit/test_learned_parts.cpp
)
target_link_libraries(unit_tests PRIVATE plushshapes plushpatterncheck plushcore GTest::gtest_main ZLIB::ZLIB)
target_compile_definitions(unit_tests PRIVATE
  PLUSH_TEST_DATA_DIR="${PLUSH_TEST_DATA_DIR}" PLUSH_SAMPLES_DIR="${PLUSH_SAMPLES_DIR}")
gtest_discover_tests(unit_tests DISCOVERY_TIMEOUT 60)

# Readers and checks on inputs large in one direction (a face of 10^6
# corners, an edge of 10^5 faces, ...): each must finish well within its
# TIMEOUT; none asserts a time.
add_executable(linear_tests unit/test_linear_inputs.cpp)
target_link_libraries(linear_tests PRIVATE plushshapes plushcore GTest::gtest_main)
target_compile_definitions(linear_tests PRIVATE
  PLUSH_TEST_DATA_DIR="${PLUSH_TEST_DATA_DIR}" PLUSHLAB_EXE="$<TARGET_FILE:plushlab>")
add_dependencies(linear_tests plushlab)
gtest_discover_tests(linear_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 60)

add_executable(filter_tests filters/test_pipeline.cpp filters/test_mesh_file_io.cpp)
target_link_libraries(filter_tests PRIVATE plushshapes plushfilters GTest::gtest_main)
target_compile_definitions(filter_tests PRIVATE
  PLUSH_TEST_DATA_DIR="${PLUSH_TEST_DATA_DIR}" PLUSH_SAMPLES_DIR="${PLUSH_SAMPLES_DIR}")
gtest_discover_tests(filter_tests DISCOVERY_TIMEOUT 60)

add_executable(e2e_tests e2e/test_cli.cpp e2e/test_pattern.cpp e2e/test_sheets.cpp e2e/test_report.cpp
  e2e/test_template_method.cpp e2e/test_wrap.cpp e2e/test_segmenter.cpp e2e/test_install.cpp)
target_link_libraries(e2e_tests PRIVATE plushfilters plushshapes plushpatterncheck GTest::gtest_main VTK::IOImage ZLIB::ZLIB)
target_compile_definitions(e2e_tests PRIVATE
  PLUSH_TEST_DATA_DIR="${PLUSH_TEST_DATA_DIR}" PLUSH_SAMPLES_DIR="${PLUSH_SAMPLES_DIR}"
  PLUSHLAB_EXE="$<TARGET_FILE:plushlab>" PLUSHLAB_RENDER_EXE="$<TARGET_FILE:plushlab-render>"
  PLUSHLAB_WORKBENCH_EXE="$<TARGET_FILE:plushlab-workbench>" CHECK_PATTERN_EXE="$<TARGET_FILE:check_pattern>"
  WITH_DISPLAY_SH="${CMAKE_CURRENT_SOURCE_DIR}/support/with_display.sh"
  CMAKE_COMMAND_PATH="${CMAKE_COMMAND}" PLUSH_BUILD_DIR="${CMAKE_BINARY_DIR}")
add_dependencies(e2e_tests plushlab plushlab-render plushlab-workbench check_pattern)
# Pattern runs that several tests only read are made once per ctest run
# (support/SharedRun.h) in a folder this fixture empties first.
set(PLUSH_SHARED_RUNS ${CMAKE_BINARY_DIR}/Testing/shared-runs)
add_test(NAME shared_runs_emptied COMMAND ${CMAKE_COMMAND} -E rm -rf ${PLUSH_SHARED_RUNS})
set_tests_properties(shared_runs_emptied PROPERTIES FIXTURES_SETUP shared_runs)
gtest_discover_tests(e2e_tests DISCOVERY_TIMEOUT 60
  PROPERTIES FIXTURES_REQUIRED shared_runs ENVIRONMENT PLUSH_TEST_CACHE=${PLUSH_SHARED_RUNS})

# Tests that draw run each on an X display of its own (a new Xvfb), so that
# ctest -j runs them side by side safely.
set(PLUSH_WITH_DISPLAY "${CMAKE_CURRENT_SOURCE_DIR}/support/with_display.sh")

# Image regression of the views against tests/baselines/.
add_executable(view_tests views/test_view_baselines.cpp)
target_link_libraries(view_tests PRIVATE plushviews plushfilters plushshapes GTest::gtest_main)
target_compile_definitions(view_tests PRIVATE PLUSH_BASELINES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/baselines")
set_target_properties(view_tests PROPERTIES CROSSCOMPILING_EMULATOR "${PLUSH_WITH_DISPLAY}")
gtest_discover_tests(view_tests DISCOVERY_TIMEOUT 60)

# The workbench (QTest); one ctest test per test function, each on its own display.
find_package(Qt5 REQUIRED COMPONENTS Test)
add_executable(ui_tests ui/test_workbench.cpp)
target_include_directories(ui_tests PRIVATE support)
set_target_properties(ui_tests PROPERTIES AUTOMOC ON)
target_link_libraries(ui_tests PRIVATE plushworkbench Qt5::Test)
target_compile_definitions(ui_tests PRIVATE
  PLUSH_TEST_DATA_DIR="${PLUSH_TEST_DATA_DIR}" PLUSH_SAMPLES_DIR="${PLUSH_SAMPLES_DIR}"
  PLUSHLAB_WORKBENCH_EXE="$<TARGET_FILE:plushlab-workbench>")
add_dependencies(ui_tests plushlab-workbench)
vtk_module_autoinit(TARGETS ui_tests MODULES VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::InteractionStyle)
foreach(test opensRunsAndEveryViewShowsTheMesh alphaReRunsOnlyTheEdgeWeightsAndChangesW
        cancelKeepsThePreviousResult badFileShowsTheErrorAndKeepsTheMesh aProjectNestedTooDeepIsRefused
        aRefusedMeshIsWrappedWhenTheOfferIsTaken
        clickSelectsAPieceInBothViewsAndHoverReadsEdgeWeights seamEditsRunAndUndoGivesBackTheSamePattern
        scriptedScreenshotWritesAPictureAndQuits aPartMovedIsMergedBackAndUndoGivesTheModelBack
        templateMethodRunsAndAChosenTemplateIsUsed theLearnedSegmenterIsChosenInThePanelAndNamesTheParts
        centreSeamsChoiceRerunsEveryStage
        maxDistortionRerunsTheRemovalAndFabricWidthOnlyTheLayout piecesTooNarrowToSewAreNamedInTheStatusBar
        stuffedToyDockStuffsEachNewPattern)
  add_test(NAME Workbench.${test} COMMAND "${PLUSH_WITH_DISPLAY}" $<TARGET_FILE:ui_tests> ${test})
endforeach()

# The desktop conventions (issue 41): settings, undo of parameters, the
# close prompt, Save As, menus, shortcuts, progress. Each test keeps its
# settings in a temporary folder of its own.
add_executable(ui_convention_tests ui/test_conventions.cpp)
target_include_directories(ui_convention_tests PRIVATE support)
set_target_properties(ui_convention_tests PROPERTIES AUTOMOC ON)
target_link_libraries(ui_convention_tests PRIVATE plushworkbench Qt5::Test nlohmann_json::nlohmann_json)
target_compile_definitions(ui_convention_tests PRIVATE
  PLUSH_SAMPLES_DIR="${PLUSH_SAMPLES_DIR}" PLUSH_VERSION="${PROJECT_VERSION}")
vtk_module_autoinit(TARGETS ui_convention_tests MODULES VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::InteractionStyle)
foreach(test settingsRoundTrip helpAboutNamesVersionLicenceAndSeeds viewMenuHasAnActionPerDock
        seamToolsHaveShortcutsInTheirTooltips runProgressCountsTheStagesDownstream
        progressReachesAHundredPercentOverTheStagesThatRun undoOfAParameterChangeRestoresTheValueAndThePattern
        closeWithUnsavedEditsAsksSaveDiscardOrCancel)
  add_test(NAME WorkbenchConventions.${test} COMMAND "${PLUSH_WITH_DISPLAY}" $<TARGET_FILE:ui_convention_tests> ${test})
endforeach()

add_subdirectory(bench)
if(PLUSH_BUILD_FUZZER)
  add_subdirectory(fuzz)
endif()

# The sewn and stuffed toy (src/simulate) on patterns made in code.
add_executable(simulate_tests unit/test_simulate.cpp)
target_link_libraries(simulate_tests PRIVATE plushcore GTest::gtest_main nlohmann_json::nlohmann_json)
gtest_discover_tests(simulate_tests DISCOVERY_TIMEOUT 60)

# The filters from Python (issue 41): the system python3 with python3-vtk9
# and the package built into build/python (when it is built, python/).
if(TARGET vtkPlushFiltersPython)
  add_test(NAME Python.Filters
    COMMAND "${PLUSH_PYTHON_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/python/test_filters.py")
  # The example of the README and examples/: on a unit sphere, H = 1.
  add_test(NAME Python.Example
    COMMAND "${PLUSH_PYTHON_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/examples/curvature.py")
  set_tests_properties(Python.Filters Python.Example PROPERTIES ENVIRONMENT "PYTHONPATH=${PLUSH_PYTHON_DIR}" TIMEOUT 120)
  set_tests_properties(Python.Example PROPERTIES PASS_REGULAR_EXPRESSION "mean curvature [^\n]*, mean (0\\.99[89]|1\\.00[0-2])")
endif()

# Experiments that print figures (docs/ holds them), built with the tests.
add_executable(segmenter_agreement tools/segmenter_agreement.cpp)
target_link_libraries(segmenter_agreement PRIVATE plushshapes)
target_compile_definitions(segmenter_agreement PRIVATE PLUSH_LABELS_DIR="${PLUSH_TEST_DATA_DIR}/labels")
