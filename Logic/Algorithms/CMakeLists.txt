# Algorithms: the thesis' algorithms, one per file, as functions and small classes over meshes
# and ITK images (docs/architecture.md). They know no scene: the library links Core's data types
# and no node class, and it is linked with --no-undefined, so a call into a node would not link.
add_library(MeshSegAlgorithms
  MeshSegAreaDiffusion.cxx
  MeshSegAreaRefinement.cxx
  MeshSegAttenuation.cxx
  MeshSegAutoSmoothing.cxx
  MeshSegCurvature.cxx
  MeshSegDecimation.cxx
  MeshSegDeformation.cxx
  MeshSegDeformationArea.cxx
  MeshSegEdgeBox.cxx
  MeshSegEdgeClassification.cxx
  MeshSegEdgeDetection.cxx
  MeshSegEdgeFilters.cxx
  MeshSegGeodesicContour.cxx
  MeshSegIcosphere.cxx
  MeshSegInterpolation.cxx
  MeshSegKernelSize.cxx
  MeshSegLabelmap.cxx
  MeshSegLabelmapSurface.cxx
  MeshSegMeshEdges.cxx
  MeshSegMeshInvariants.cxx
  MeshSegMotionTracking.cxx
  MeshSegNoiseEstimate.cxx
  MeshSegOutlineDeformation.cxx
  MeshSegQualityMetrics.cxx
  MeshSegRegionGrowing.cxx
  MeshSegSelfIntersection.cxx
  MeshSegSliceCut.cxx
  MeshSegSliceDrag.cxx
  MeshSegSlicePlane.cxx
  MeshSegSmoothing.cxx
  MeshSegSqrt3Subdivision.cxx
  MeshSegStickyEdges.cxx
  MeshSegSurfaceComparison.cxx
  MeshSegSurfaceDistance.cxx
  MeshSegTransforms.cxx
)
# -O3 in RelWithDebInfo too: the algorithms run on OpenMesh's small vector types, whose loops GCC
# unrolls only at -O3. Measured: Sticky Edges 5.1 -> 4.5 ms, the post-drop step 12.6 -> 7.0 ms
# (docs/performance.md); no result changes (no fast-math, no FMA contraction on x86-64).
target_compile_options(MeshSegAlgorithms PRIVATE $<$<CONFIG:RelWithDebInfo>:-O3>)
generate_export_header(MeshSegAlgorithms EXPORT_FILE_NAME MeshSegAlgorithmsExport.h
  EXPORT_MACRO_NAME MESHSEGALGORITHMS_EXPORT)
target_include_directories(MeshSegAlgorithms PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(MeshSegAlgorithms
  PUBLIC MeshSegCore
  PRIVATE ${ITK_LIBRARIES} VTK::FiltersCore VTK::FiltersGeneral VTK::ImagingStencil VTK::CommonDataModel)
if(NOT MESHSEG_SANITIZERS)
  target_link_options(MeshSegAlgorithms PRIVATE -Wl,--no-undefined)
endif()
