# Host: MeshStudio, the application the module plugs into. Three parts: the module interface
# (the only host library a module links), the application library (main window, views, plugin
# manager; linked by the GUI tests and benchmarks) and the program.
add_library(MeshStudioModuleInterface qMeshStudioModuleInterface.h qMeshStudioModuleInterface.cxx)
set_target_properties(MeshStudioModuleInterface PROPERTIES AUTOMOC ON)
generate_export_header(MeshStudioModuleInterface EXPORT_FILE_NAME MeshStudioModuleInterfaceExport.h
                       EXPORT_MACRO_NAME MESHSTUDIOMODULEINTERFACE_EXPORT)
target_include_directories(MeshStudioModuleInterface PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(MeshStudioModuleInterface PUBLIC Qt5::Widgets)

add_library(MeshStudioApp
  qMeshStudioMainWindow.cxx
  qMeshStudioPluginManager.cxx
  qMeshStudioRenderSurface.cxx
  qMeshStudioSafeApplication.cxx
  qMeshStudioSliceViewWidget.cxx
  qMeshStudioThreeDViewWidget.cxx
  qMeshStudioVolumeDisplay.cxx
)
set_target_properties(MeshStudioApp PROPERTIES AUTOMOC ON CXX_VISIBILITY_PRESET default VISIBILITY_INLINES_HIDDEN OFF)
target_include_directories(MeshStudioApp PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(MeshStudioApp
  PUBLIC MeshStudioModuleInterface MeshSegMRML Qt5::Widgets VTK::GUISupportQt VTK::RenderingOpenGL2
  PRIVATE MeshSegDemo Qt5::Concurrent ${ITK_LIBRARIES} VTK::InteractionStyle VTK::RenderingCore VTK::CommonColor)
vtk_module_autoinit(TARGETS MeshStudioApp MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle)

add_executable(MeshStudio MeshStudio.cxx)
set_target_properties(MeshStudio PROPERTIES AUTOMOC ON)
target_link_libraries(MeshStudio PRIVATE MeshStudioApp)
