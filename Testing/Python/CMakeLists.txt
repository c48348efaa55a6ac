# Python tests of the bindings and of the `meshseg` command (pytest), registered in CTest.
set(MESHSEG_PYTEST_ENVIRONMENT
  "PYTHONPATH=${MESHSEG_PYTHON_OUTPUT_DIRECTORY}"
  "MESHSEG_DEMO_DATA=${MESHSEG_TEST_DATA_DIR}"
  "MESHSEG_CLI=$<TARGET_FILE:meshseg>"
  "MESHSEG_SHARED_DATA=${PROJECT_SOURCE_DIR}/../shared/data"
  "PYTHONDONTWRITEBYTECODE=1")
foreach(test_file test_bindings test_cli test_fewer_interactions test_logic test_propagation test_segmentations test_segmentation_files test_hostile_inputs test_bad_corpus
    test_soak test_batch test_threads)
  add_test(NAME python_${test_file}
    COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/${test_file}.py)
  if(test_file STREQUAL "test_bad_corpus" OR test_file STREQUAL "test_soak") # they measure their memory
    set(sanitized ${MESHSEG_SANITIZED_MEMORY_PYTHON_ENVIRONMENT})
  else()
    set(sanitized ${MESHSEG_SANITIZED_PYTHON_ENVIRONMENT})
  endif()
  set(environment ${MESHSEG_PYTEST_ENVIRONMENT} ${sanitized})
  set_tests_properties(python_${test_file} PROPERTIES
    ENVIRONMENT "${environment}"
    FIXTURES_REQUIRED demo_data)
endforeach()
set_tests_properties(python_test_soak PROPERTIES LABELS soak)
