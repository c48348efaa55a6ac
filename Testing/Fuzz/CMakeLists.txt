# libFuzzer targets (configure with clang and -DMESHSEG_FUZZERS=ON; .ci/fuzz does it): the mesh
# readers, the volume reader, the scene reader, the operation-JSON reader and the .seg.nrrd reader, each on a seed
# corpus made by Testing/Data/bad/make_bad_corpus.py plus valid files. CTest label "fuzz": a short
# run of each; docs/reliability.md gives the longer one.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "MESHSEG_FUZZERS needs clang (libFuzzer)")
endif()

# The operation records (and the smoothing names they check), compiled here so that the fuzzers need no whole logic library.
add_library(MeshSegFuzzOperations STATIC ${PROJECT_SOURCE_DIR}/Logic/Editing/MeshSegOperation.cxx
  ${PROJECT_SOURCE_DIR}/Logic/Algorithms/MeshSegSmoothing.cxx)
# Both libraries' export macros, empty in this static library.
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/MeshSegLogicExport.h "#pragma once\n#define MESHSEGLOGIC_EXPORT\n")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/MeshSegAlgorithmsExport.h "#pragma once\n#define MESHSEGALGORITHMS_EXPORT\n")
target_include_directories(MeshSegFuzzOperations PUBLIC ${PROJECT_SOURCE_DIR}/Logic/Editing
  ${PROJECT_SOURCE_DIR}/Logic/Algorithms ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(MeshSegFuzzOperations PUBLIC MeshSegMRML PRIVATE nlohmann_json::nlohmann_json)

set(MESHSEG_FUZZ_SEEDS ${CMAKE_CURRENT_BINARY_DIR}/seeds)
add_custom_command(OUTPUT ${MESHSEG_FUZZ_SEEDS}/MANIFEST.json
  COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/Testing/Data/bad/make_bad_corpus.py ${MESHSEG_FUZZ_SEEDS}
  DEPENDS ${PROJECT_SOURCE_DIR}/Testing/Data/bad/make_bad_corpus.py)
add_custom_target(MeshSegFuzzSeeds ALL DEPENDS ${MESHSEG_FUZZ_SEEDS}/MANIFEST.json)

set(MESHSEG_FUZZ_SECONDS 60 CACHE STRING "Seconds of each fuzzer's CTest run")
foreach(target mesh_reader volume_reader scene_reader operations_json segmentation_reader)
  add_executable(fuzz_${target} fuzz_${target}.cxx)
  target_link_libraries(fuzz_${target} PRIVATE MeshSegMRML MeshSegFuzzOperations ${ITK_LIBRARIES})
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  add_dependencies(fuzz_${target} MeshSegFuzzSeeds)
endforeach()

# Which seed folder each fuzzer starts from.
set(seeds_mesh_reader mesh)
set(seeds_volume_reader volume)
set(seeds_scene_reader scene)
set(seeds_operations_json operations)
set(seeds_segmentation_reader segmentation)
foreach(target mesh_reader volume_reader scene_reader operations_json segmentation_reader)
  set(work ${CMAKE_CURRENT_BINARY_DIR}/corpus_${target})
  add_test(NAME fuzz.${target}
    COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=1
      LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/Testing/Sanitizers/lsan.supp:print_suppressions=0
      $<TARGET_FILE:fuzz_${target}> -max_total_time=${MESHSEG_FUZZ_SECONDS} -rss_limit_mb=4096 -timeout=20
      -max_len=65536 -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/crash_${target}_
      ${work} ${MESHSEG_FUZZ_SEEDS}/${seeds_${target}})
  set_tests_properties(fuzz.${target} PROPERTIES LABELS fuzz TIMEOUT 900)
  file(MAKE_DIRECTORY ${work})
endforeach()
