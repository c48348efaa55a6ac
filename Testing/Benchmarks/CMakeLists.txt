# Google Benchmark: `meshseg_bench`, ours side by side with the library baselines. Not timed in
# CI; the smoke test only checks that the smallest cases run.
find_package(benchmark REQUIRED)
add_executable(meshseg_bench meshseg_bench.cxx meshseg_bench_segmentations.cxx)
target_link_libraries(meshseg_bench PRIVATE MeshSegLogic MeshSegDemo OpenMeshTools ${ITK_LIBRARIES} benchmark::benchmark
  VTK::CommonCore VTK::CommonDataModel VTK::FiltersCore VTK::FiltersGeneral VTK::ImagingStencil)
target_include_directories(meshseg_bench PRIVATE ${CMAKE_SOURCE_DIR}/Testing/Cxx)
add_test(NAME benchmark_smoke COMMAND meshseg_bench --benchmark_filter=/20480$|/10242$ --benchmark_min_time=0.001)
