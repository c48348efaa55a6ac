# The `meshseg` Python module (pybind11), built for /usr/bin/python3 into <build>/python.
if(NOT Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python for the bindings")
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(Python COMPONENTS Interpreter Development NumPy REQUIRED)
find_package(pybind11 CONFIG REQUIRED)
pybind11_add_module(meshseg_python MODULE meshseg_python.cxx MeshSegPythonConversions.cxx
  MeshSegPythonSegmentations.cxx)
set_target_properties(meshseg_python PROPERTIES
  OUTPUT_NAME meshseg
  LIBRARY_OUTPUT_DIRECTORY ${MESHSEG_PYTHON_OUTPUT_DIRECTORY})
target_link_libraries(meshseg_python PRIVATE MeshSegLogic ${ITK_LIBRARIES})
