# The `meshseg` command: a thin layer over the logic (docs/scripting-api.md); `meshseg batch`
# hands over to the Python runner (meshseg.batch) with this Python.
if(NOT Python_EXECUTABLE)
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python for the bindings")
endif()
add_executable(meshseg meshseg.cxx MeshSegCliSegmentations.cxx MeshSegCliBatch.cxx)
target_compile_definitions(meshseg PRIVATE MESHSEG_PYTHON_EXECUTABLE="${Python_EXECUTABLE}")
target_link_libraries(meshseg PRIVATE MeshSegLogic MeshSegDemo ${ITK_LIBRARIES})
