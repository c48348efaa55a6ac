# Logic: the facade vtkSlicerMeshSegmentationLogic, which applies the algorithms to the scene's
# nodes; Editing/ (operation records, undo history, the transaction of one operation, the 4D
# propagation) and the adapters from nodes to the algorithms. No Qt.
add_subdirectory(Algorithms)

add_library(MeshSegLogic
  Editing/MeshSegDeformationRecord.cxx
  Editing/MeshSegDropStages.cxx
  Editing/MeshSegEditSession.cxx
  Editing/MeshSegItemEditor.cxx
  Editing/MeshSegItemEdits.cxx
  Editing/MeshSegItemTasks.cxx
  Editing/MeshSegLiveTransform.cxx
  Editing/MeshSegMeshTracking.cxx
  Editing/MeshSegMeshTransaction.cxx
  Editing/MeshSegOperation.cxx
  Editing/MeshSegOptimisationEdits.cxx
  Editing/MeshSegOutlineEdit.cxx
  Editing/MeshSegPropagation.cxx
  Editing/MeshSegTransformRecords.cxx
  Editing/MeshSegUndoHistory.cxx
  MeshSegCutterCache.cxx
  MeshSegEdgeMaps.cxx
  MeshSegLogicReplay.cxx
  MeshSegNodeAdapters.cxx
  MeshSegSegmentations.cxx
  vtkSlicerMeshSegmentationLogic.cxx
  vtkSlicerMeshSegmentationLogicEdges.cxx
  vtkSlicerMeshSegmentationLogicFourD.cxx
  vtkSlicerMeshSegmentationLogicGrow.cxx
  vtkSlicerMeshSegmentationLogicOutline.cxx
)
target_compile_options(MeshSegLogic PRIVATE $<$<CONFIG:RelWithDebInfo>:-O3>) # as the algorithms (Algorithms/CMakeLists.txt)
generate_export_header(MeshSegLogic EXPORT_FILE_NAME MeshSegLogicExport.h EXPORT_MACRO_NAME MESHSEGLOGIC_EXPORT)
target_include_directories(MeshSegLogic PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/Editing ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(MeshSegLogic
  PUBLIC MeshSegAlgorithms MeshSegMRML
  PRIVATE ${ITK_LIBRARIES} VTK::CommonDataModel nlohmann_json::nlohmann_json)

add_subdirectory(Demo)
add_subdirectory(CLI)
if(MESHSEG_BUILD_PYTHON)
  add_subdirectory(Python)
endif()
