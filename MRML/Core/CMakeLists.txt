# Core: the data types every layer shares (the surface mesh, the image type and the comparison of
# two images' grids, edge voxels, the error types), the mesh builder that checks a mesh's input, and the conversion to and from VTK's
# polydata. No scene, no nodes: the algorithms (Logic/Algorithms) build on this alone.
add_library(MeshSegCore
  MeshSegEdgeVoxels.cxx
  MeshSegImageGeometry.cxx
  MeshSegLocalNormals.cxx
  MeshSegMeshBuilder.cxx
  MeshSegPolyDataConversion.cxx
)
generate_export_header(MeshSegCore EXPORT_FILE_NAME MeshSegCoreExport.h EXPORT_MACRO_NAME MESHSEGCORE_EXPORT)
target_include_directories(MeshSegCore PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR} ${ITK_INCLUDE_DIRS})
target_link_libraries(MeshSegCore PUBLIC OpenMeshCore VTK::CommonCore VTK::CommonDataModel PRIVATE ITKCommon VTK::FiltersCore)
