# C++ tests (GoogleTest), one file per class or algorithm, registered with CTest.
set(MESHSEG_TEST_TEMPORARY_DIR ${CMAKE_BINARY_DIR}/Testing/Temporary)
file(MAKE_DIRECTORY ${MESHSEG_TEST_TEMPORARY_DIR})

function(meshseg_add_test_executable name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBRARIES" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBRARIES} GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE MESHSEG_TEST_TEMPORARY_DIR="${MESHSEG_TEST_TEMPORARY_DIR}")
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60)
endfunction()

# MRML is tested without Logic.
meshseg_add_test_executable(MeshSegMRMLTests
  SOURCES
    MeshSegMeshIOTest.cxx
    MeshSegVolumeIOTest.cxx
    vtkMRMLMeshNodeTest.cxx
    vtkMRMLMeshSegVolumeNodeTest.cxx
    vtkMRMLVolumeSequenceNodeTest.cxx
    vtkMeshSegSceneTest.cxx
  LIBRARIES MeshSegMRML ${ITK_LIBRARIES} VTK::CommonCore VTK::CommonDataModel)

meshseg_add_test_executable(MeshSegLogicTests
  SOURCES
    MeshSegCurvatureTest.cxx
    MeshSegDecimationTest.cxx
    MeshSegDeformationTest.cxx
    MeshSegEdgesTest.cxx
    MeshSegIcosphereTest.cxx
    MeshSegInterpolationTest.cxx
    MeshSegLabelmapTest.cxx
    MeshSegMeshInvariantsTest.cxx
    MeshSegMeshTransactionTest.cxx
    MeshSegMotionTrackingTest.cxx
    MeshSegOperationTableTest.cxx
    MeshSegPhantomsTest.cxx
    MeshSegPropagationTest.cxx
    MeshSegQualityMetricsTest.cxx
    MeshSegSafeEditsTest.cxx
    MeshSegSceneLoadingTest.cxx
    MeshSegSelfIntersectionTest.cxx
    MeshSegSliceCutTest.cxx
    MeshSegSmoothingTest.cxx
    MeshSegSqrt3SubdivisionTest.cxx
    MeshSegStartsAndOutlinesTest.cxx
    MeshSegStickyEdgesTest.cxx
    MeshSegUndoHistoryTest.cxx
    vtkSlicerMeshSegmentationLogicTest.cxx
  LIBRARIES MeshSegLogic MeshSegDemo ${ITK_LIBRARIES} VTK::ImagingStencil)
target_compile_definitions(MeshSegLogicTests PRIVATE MESHSEG_REAL_DATA_DIR="${PROJECT_SOURCE_DIR}/Testing/Data/real")
