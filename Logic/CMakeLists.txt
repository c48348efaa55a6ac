# Logic: the thesis' algorithms as free functions over meshes and images, and the functions that
# apply them to scene nodes. No Qt.
add_library(MeshSegLogic
  MeshSegAreaRefinement.cxx
  MeshSegAttenuation.cxx
  MeshSegAutoSmoothing.cxx
  MeshSegCurvature.cxx
  MeshSegDeformation.cxx
  MeshSegDeformationArea.cxx
  MeshSegDecimation.cxx
  MeshSegEdgeBox.cxx
  MeshSegEdgeClassification.cxx
  MeshSegEdgeDetection.cxx
  MeshSegIcosphere.cxx
  MeshSegLabelmap.cxx
  MeshSegInterpolation.cxx
  MeshSegMeshInvariants.cxx
  MeshSegMeshTransaction.cxx
  MeshSegMotionTracking.cxx
  MeshSegNoiseEstimate.cxx
  MeshSegOperation.cxx
  MeshSegPropagation.cxx
  MeshSegQualityMetrics.cxx
  MeshSegSelfIntersection.cxx
  MeshSegSliceCut.cxx
  MeshSegSmoothing.cxx
  MeshSegSqrt3Subdivision.cxx
  MeshSegStickyEdges.cxx
  MeshSegSurfaceDistance.cxx
  MeshSegTransforms.cxx
  MeshSegUndoHistory.cxx
  vtkSlicerMeshSegmentationLogic.cxx
  vtkSlicerMeshSegmentationLogicFourD.cxx
)
# -O3 in RelWithDebInfo too: the algorithms run on OpenMesh's small vector types, whose loops GCC
# unrolls only at -O3. Measured: Sticky Edges 5.1 -> 4.5 ms, the post-drop step 12.6 -> 7.0 ms
# (docs/performance.md); no result changes (no fast-math, no FMA contraction on x86-64).
target_compile_options(MeshSegLogic PRIVATE $<$<CONFIG:RelWithDebInfo>:-O3>)
generate_export_header(MeshSegLogic EXPORT_FILE_NAME MeshSegLogicExport.h EXPORT_MACRO_NAME MESHSEGLOGIC_EXPORT)
target_include_directories(MeshSegLogic PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(MeshSegLogic
  PUBLIC MeshSegMRML
  PRIVATE ${ITK_LIBRARIES} VTK::FiltersGeneral VTK::ImagingStencil VTK::CommonDataModel nlohmann_json::nlohmann_json)

add_subdirectory(Demo)
add_subdirectory(CLI)
if(MESHSEG_BUILD_PYTHON)
  add_subdirectory(Python)
endif()
