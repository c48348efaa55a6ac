# Google Benchmark: `meshseg_bench`, ours side by side with the library baselines. Not timed in
# CI; the smoke test only checks that the smallest cases run.
find_package(benchmark REQUIRED)
add_executable(meshseg_bench meshseg_bench.cxx meshseg_bench_segmentations.cxx)
target_link_libraries(meshseg_bench PRIVATE MeshSegLogic MeshSegDemo OpenMeshTools ${ITK_LIBRARIES} benchmark::benchmark
  VTK::CommonCore VTK::CommonDataModel VTK::FiltersCore VTK::FiltersGeneral VTK::ImagingStencil)
target_include_directories(meshseg_bench PRIVATE ${CMAKE_SOURCE_DIR}/Testing/Cxx)
add_test(NAME benchmark_smoke COMMAND meshseg_bench --benchmark_filter=/20480$|/10242$ --benchmark_min_time=0.001)

# `meshseg batch` over a generated cohort (24 time series, Track Mesh of a 20480-triangle mesh to 10
# time points) on 1 and 2 workers, beside the shell loop of `meshseg track` it replaces.
if(MESHSEG_BUILD_PYTHON)
  add_executable(meshseg_batch_bench meshseg_batch_bench.cxx)
  target_link_libraries(meshseg_batch_bench PRIVATE benchmark::benchmark nlohmann_json::nlohmann_json)
  target_compile_definitions(meshseg_batch_bench PRIVATE
    MESHSEG_CLI="$<TARGET_FILE:meshseg>"
    MESHSEG_PYTHON="${Python_EXECUTABLE}"
    MESHSEG_PYTHON_DIR="${MESHSEG_PYTHON_OUTPUT_DIRECTORY}"
    MESHSEG_COHORT_SCRIPT="${CMAKE_SOURCE_DIR}/Testing/Python/batch_cohort.py")
  add_dependencies(meshseg_batch_bench meshseg meshseg_python)
endif()
