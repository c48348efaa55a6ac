# The `meshseg` Python package, built for /usr/bin/python3 into <build>/python/meshseg: the
# compiled module (pybind11) as meshseg._core, and the pure Python parts beside it (the batch
# runner, meshseg.batch).
if(NOT Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python for the bindings")
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(Python COMPONENTS Interpreter Development NumPy REQUIRED)
find_package(pybind11 CONFIG REQUIRED)
pybind11_add_module(meshseg_python MODULE meshseg_python.cxx MeshSegPythonConversions.cxx
  MeshSegPythonSegmentations.cxx)
set_target_properties(meshseg_python PROPERTIES
  OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY ${MESHSEG_PYTHON_OUTPUT_DIRECTORY}/meshseg)
target_link_libraries(meshseg_python PRIVATE MeshSegLogic ${ITK_LIBRARIES})

set(meshseg_python_sources
  meshseg/__init__.py
  meshseg/batch/__init__.py
  meshseg/batch/__main__.py
  meshseg/batch/manifest.py
  meshseg/batch/outputs.py
  meshseg/batch/study.py
  meshseg/batch/progress.py
  meshseg/batch/runner.py
  meshseg/batch/worker.py)
foreach(source ${meshseg_python_sources})
  configure_file(${source} ${MESHSEG_PYTHON_OUTPUT_DIRECTORY}/${source} COPYONLY)
endforeach()
