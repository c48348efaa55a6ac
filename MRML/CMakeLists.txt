# MRML: the scene and its nodes, XML scene files and file IO. No Logic, no Qt. Core/ holds the
# data types the scene shares with the algorithms.
add_subdirectory(Core)

add_library(MeshSegMRML
  MeshSegDeclaredSpacing.cxx
  MeshSegFileUtilities.cxx
  MeshSegLabelDescriptionFile.cxx
  MeshSegMeshFormats.cxx
  MeshSegMeshIO.cxx
  MeshSegSceneLoading.cxx
  MeshSegSegmentationFile.cxx
  MeshSegText.cxx
  MeshSegVTKMessageCapture.cxx
  MeshSegVolumeIO.cxx
  vtkMRMLEdgeMapNode.cxx
  vtkMRMLMeshDisplayNode.cxx
  vtkMRMLMeshNode.cxx
  vtkMRMLMeshSegNode.cxx
  vtkMRMLMeshSegVolumeNode.cxx
  vtkMRMLVolumeSequenceNode.cxx
  vtkMeshSegScene.cxx
)
generate_export_header(MeshSegMRML EXPORT_FILE_NAME MeshSegMRMLExport.h EXPORT_MACRO_NAME MESHSEGMRML_EXPORT)
target_include_directories(MeshSegMRML PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR} ${ITK_INCLUDE_DIRS})
target_link_libraries(MeshSegMRML
  PUBLIC MeshSegCore OpenMeshCore VTK::CommonCore VTK::CommonDataModel
  PRIVATE ${ITK_LIBRARIES} ZLIB::ZLIB VTK::FiltersCore VTK::IOGeometry VTK::IOLegacy VTK::IOPLY VTK::IOXML VTK::IOXMLParser)
vtk_module_autoinit(TARGETS MeshSegMRML MODULES VTK::CommonCore VTK::IOXML)
