# GUI tests (QTest) of MeshStudio with the MeshSegmentation plugin, run under xvfb-run (label gui),
# and the GUI benchmark meshseg_gui_bench.
find_program(XVFB_RUN xvfb-run REQUIRED)

# A plugin built for another module interface version, which the host must refuse unloaded.
add_library(WrongVersionTestPlugin MODULE WrongVersionPlugin.cxx)
set_target_properties(WrongVersionTestPlugin PROPERTIES AUTOMOC ON
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/wrong-version-plugins)
target_link_libraries(WrongVersionTestPlugin PRIVATE Qt5::Core)

add_executable(MeshStudioGuiTest MeshStudioGuiTest.cxx)
set_target_properties(MeshStudioGuiTest PROPERTIES AUTOMOC ON)
target_link_libraries(MeshStudioGuiTest PRIVATE MeshStudioApp MeshSegWidgets MeshSegLogic Qt5::Test VTK::RenderingCore)
add_dependencies(MeshStudioGuiTest qSlicerMeshSegmentationModule WrongVersionTestPlugin meshseg)

foreach(test_function
    pluginIsListedInThePluginsMenu
    aPluginOfAnotherInterfaceVersionIsRefused
    rightDragInASliceViewDeformsAsTheLogicDoes
    rightDragTranslatesInTranslateMode
    shiftWheelAndTheKernelSliderAgree
    clicksInTheThreeDViewMarkTriangles
    cancelDuringEdgeDetectionLeavesTheSceneUnchanged
    stickyEdgesFindsItsEdgesOffTheGuiThread
    otherViewsFollowCoalescedWhileTheDraggedViewRendersEveryMove
    thePanelAndTheViewsFollowAChangeMadeOutside
    edgeOverlayShowsTheDetectedEdges
    aStartSphereIsPlacedWhereTheUserClicks
    aLeftDragDrawsAnOutlineThatTheCutFollows
    growFromClickReplacesTheStartAsTheLogicDoes
    aStartSphereOnAFourDDataSetIsTheDisplayedItemsMesh
    aClickInTheHistoryGoesBackToThatStep
    aFourDDataSetSwitchesVolumesWithTheArrowKeys
    severalVolumeFilesAreOneFourDDataSetInTheirOrder
    theMeshCanBeCutOffAtAPlaneInTheThreeDView
    setMeshAndPropagationFromThePanel
    theCommandLineOpensA4DFileAndAMeshTogether
    screenshotsShowTheCutsAndTheArea)
  add_test(NAME gui.${test_function}
    COMMAND ${XVFB_RUN} -a -s "-screen 0 1600x1200x24" $<TARGET_FILE:MeshStudioGuiTest> ${test_function}
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(gui.${test_function} PROPERTIES LABELS gui TIMEOUT 300
    ENVIRONMENT "${MESHSEG_SANITIZED_GUI_ENVIRONMENT}")
endforeach()

# From a bare start, on the real MRI crops of Testing/Data/real and the shared MRI.
add_executable(MeshStudioBareStartTest MeshStudioBareStartTest.cxx)
set_target_properties(MeshStudioBareStartTest PROPERTIES AUTOMOC ON)
target_link_libraries(MeshStudioBareStartTest PRIVATE MeshStudioApp MeshSegWidgets MeshSegLogic Qt5::Test VTK::RenderingCore ITKCommon)
target_compile_definitions(MeshStudioBareStartTest PRIVATE
  MESHSEG_REAL_DATA_DIR="${PROJECT_SOURCE_DIR}/Testing/Data/real"
  MESHSEG_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data"
  MESHSEG_SEGMENTATION_FIXTURES_DIR="${MESHSEG_SEGMENTATION_FIXTURES_DIR}")
add_dependencies(MeshStudioBareStartTest qSlicerMeshSegmentationModule)
foreach(test_function
    aVolumeFromABareStartGetsAFirstSegmentation
    fileOpenVolumeReadsOffTheGuiThread
    aVolumeOfAnotherSizeOpensAsItsOwn
    badAndMismatchedFilesLeaveTheSceneAsItWas
    anExceptionInAnEventHandlerIsShownAndTheWindowGoesOn
    theNavigationShowsWhatTheUserPointsAtAndSets
    theMeshBoxNamesShowsAndRemovesTheMesh
    operationsSayWhatTheyDidOrWhyNothing
    aScaledBackDropIsExplainedInTheView
    aSlicerSegmentationIsImportedEditedExportedAndImportedAgain
    theHistoryAndTheAreasAreInSight)
  add_test(NAME gui.bare.${test_function}
    COMMAND ${XVFB_RUN} -a -s "-screen 0 1600x1200x24" $<TARGET_FILE:MeshStudioBareStartTest> ${test_function}
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(gui.bare.${test_function} PROPERTIES LABELS gui TIMEOUT 300
    ENVIRONMENT "${MESHSEG_SANITIZED_GUI_ENVIRONMENT}" FIXTURES_REQUIRED segmentation_fixtures)
endforeach()

# The one test with real X events (xdotool through the X server, not QTest's synthetic events).
add_test(NAME gui.xdotool_smoke
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/xdotool_smoke.py
          $<TARGET_FILE:MeshStudio> $<TARGET_FILE:meshseg>)
set_tests_properties(gui.xdotool_smoke PROPERTIES LABELS gui TIMEOUT 300
  ENVIRONMENT "${MESHSEG_SANITIZED_GUI_ENVIRONMENT}") # MeshStudio and meshseg inherit it

find_package(benchmark REQUIRED)
add_executable(meshseg_gui_bench meshseg_gui_bench.cxx)
set_target_properties(meshseg_gui_bench PROPERTIES AUTOMOC ON)
target_link_libraries(meshseg_gui_bench PRIVATE MeshStudioApp MeshSegWidgets MeshSegLogic Qt5::Test benchmark::benchmark)
add_dependencies(meshseg_gui_bench qSlicerMeshSegmentationModule meshseg)
# Not timed in CI: the smoke test checks that the smallest cases run.
add_test(NAME gui.benchmark_smoke
  COMMAND ${XVFB_RUN} -a -s "-screen 0 3400x1500x24" $<TARGET_FILE:meshseg_gui_bench>
          --benchmark_filter=/20480$ --benchmark_min_time=0.001)
set_tests_properties(gui.benchmark_smoke PROPERTIES LABELS gui TIMEOUT 300
  ENVIRONMENT "${MESHSEG_SANITIZED_GUI_ENVIRONMENT}")
