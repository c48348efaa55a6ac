# Demo: the synthetic phantoms with their ground truth and the built-in demo data set, for the
# meshseg command, MeshStudio's --demo, the tests and the benchmarks; not part of the product's
# logic.
add_library(MeshSegDemo
  MeshSegDemoData.cxx
  MeshSegPhantoms.cxx
)
generate_export_header(MeshSegDemo EXPORT_FILE_NAME MeshSegDemoExport.h EXPORT_MACRO_NAME MESHSEGDEMO_EXPORT)
target_include_directories(MeshSegDemo PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(MeshSegDemo PUBLIC MeshSegLogic PRIVATE ${ITK_LIBRARIES})
