# The module: the plugin MeshStudio loads (qSlicerMeshSegmentationModule) and its panel. Built
# into <build>/bin/plugins, the host's default plugin directory.
add_library(qSlicerMeshSegmentationModule MODULE
  qSlicerMeshSegmentationModule.cxx
  qSlicerMeshSegmentationModuleWidget.cxx
  ${PROJECT_SOURCE_DIR}/Resources/MeshSegmentation.qrc
)
set_target_properties(qSlicerMeshSegmentationModule PROPERTIES
  AUTOMOC ON AUTORCC ON
  LIBRARY_OUTPUT_DIRECTORY ${MESHSTUDIO_PLUGIN_DIRECTORY}
  PREFIX "lib")
target_include_directories(qSlicerMeshSegmentationModule PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(qSlicerMeshSegmentationModule PRIVATE MeshStudioModuleInterface MeshSegWidgets MeshSegLogic
  VTK::GUISupportQt)
add_dependencies(MeshStudio qSlicerMeshSegmentationModule)
