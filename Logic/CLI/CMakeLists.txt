# The `meshseg` command: a thin layer over the logic (docs/scripting-api.md).
add_executable(meshseg meshseg.cxx MeshSegCliSegmentations.cxx)
target_link_libraries(meshseg PRIVATE MeshSegLogic MeshSegDemo ${ITK_LIBRARIES})
