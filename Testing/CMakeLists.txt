find_package(GTest REQUIRED)
include(GoogleTest)

add_subdirectory(Data)
add_subdirectory(Benchmarks)
add_subdirectory(Cxx)
if(MESHSEG_BUILD_PYTHON)
  add_subdirectory(Python)
endif()
