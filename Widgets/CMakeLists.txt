# Widgets: reusable Qt/VTK widgets over the logic and the scene (no knowledge of the host or the
# module): the panel's areas, the history list, and the slice-view and 3D-view editors.
add_library(MeshSegWidgets
  qMeshSegEdgeDetectionWidget.cxx
  qMeshSegEditSettings.cxx
  qMeshSegHistoryWidget.cxx
  qMeshSegOptimisationWidget.cxx
  qMeshSegSetMeshDialog.cxx
  qMeshSegSliceCutEditor.cxx
  qMeshSegThreeDEditor.cxx
  qMeshSegTransformDeformWidget.cxx
)
set_target_properties(MeshSegWidgets PROPERTIES AUTOMOC ON)
generate_export_header(MeshSegWidgets EXPORT_FILE_NAME MeshSegWidgetsExport.h EXPORT_MACRO_NAME MESHSEGWIDGETS_EXPORT)
target_include_directories(MeshSegWidgets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(MeshSegWidgets
  PUBLIC MeshSegLogic Qt5::Widgets VTK::RenderingCore
  PRIVATE VTK::RenderingOpenGL2 VTK::CommonDataModel)
