# The simulated-user evaluation on the real MRI (pytest), CTest label "evaluation". Its report
# (table, JSON, Dice plot) is written to the build tree; docs/evaluation.md quotes one.
# Under the sanitizers (.ci/sanitize) the evaluation runs about four times slower.
if(MESHSEG_SANITIZERS)
  set(MESHSEG_EVALUATION_TIMEOUT 7200)
else()
  set(MESHSEG_EVALUATION_TIMEOUT 1800)
endif()
add_test(NAME evaluation_simulated_user
  COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_evaluation.py)
set_tests_properties(evaluation_simulated_user PROPERTIES
  LABELS evaluation
  TIMEOUT ${MESHSEG_EVALUATION_TIMEOUT}
  ENVIRONMENT "PYTHONPATH=${MESHSEG_PYTHON_OUTPUT_DIRECTORY};MESHSEG_EVALUATION_OUTPUT=${CMAKE_BINARY_DIR}/Testing/Evaluation;PYTHONDONTWRITEBYTECODE=1;${MESHSEG_SANITIZED_PYTHON_ENVIRONMENT}")

add_test(NAME evaluation_propagation
  COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_propagation_evaluation.py)
set_tests_properties(evaluation_propagation PROPERTIES
  LABELS evaluation
  TIMEOUT ${MESHSEG_EVALUATION_TIMEOUT}
  FIXTURES_REQUIRED demo_data
  ENVIRONMENT "PYTHONPATH=${MESHSEG_PYTHON_OUTPUT_DIRECTORY};MESHSEG_EVALUATION_OUTPUT=${CMAKE_BINARY_DIR}/Testing/Evaluation;MESHSEG_DEMO_DATA=${MESHSEG_TEST_DATA_DIR};PYTHONDONTWRITEBYTECODE=1;${MESHSEG_SANITIZED_PYTHON_ENVIRONMENT}")

add_test(NAME evaluation_correspondences
  COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_correspondence_evaluation.py)
set_tests_properties(evaluation_correspondences PROPERTIES
  LABELS evaluation
  TIMEOUT ${MESHSEG_EVALUATION_TIMEOUT}
  FIXTURES_REQUIRED demo_data
  ENVIRONMENT "PYTHONPATH=${MESHSEG_PYTHON_OUTPUT_DIRECTORY};MESHSEG_EVALUATION_OUTPUT=${CMAKE_BINARY_DIR}/Testing/Evaluation;MESHSEG_DEMO_DATA=${MESHSEG_TEST_DATA_DIR};PYTHONDONTWRITEBYTECODE=1;${MESHSEG_SANITIZED_PYTHON_ENVIRONMENT}")

add_test(NAME evaluation_correction
  COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_correction_evaluation.py)
set_tests_properties(evaluation_correction PROPERTIES
  LABELS evaluation
  TIMEOUT ${MESHSEG_EVALUATION_TIMEOUT}
  ENVIRONMENT "PYTHONPATH=${MESHSEG_PYTHON_OUTPUT_DIRECTORY};MESHSEG_EVALUATION_OUTPUT=${CMAKE_BINARY_DIR}/Testing/Evaluation;PYTHONDONTWRITEBYTECODE=1;${MESHSEG_SANITIZED_PYTHON_ENVIRONMENT}")

add_test(NAME evaluation_interactions
  COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_interaction_evaluation.py)
set_tests_properties(evaluation_interactions PROPERTIES
  LABELS evaluation
  TIMEOUT ${MESHSEG_EVALUATION_TIMEOUT}
  ENVIRONMENT "PYTHONPATH=${MESHSEG_PYTHON_OUTPUT_DIRECTORY};MESHSEG_EVALUATION_OUTPUT=${CMAKE_BINARY_DIR}/Testing/Evaluation;PYTHONDONTWRITEBYTECODE=1;${MESHSEG_SANITIZED_PYTHON_ENVIRONMENT}")
# The two longest tests start first (a fresh build has no cost data), so that ctest -j2 runs the
# rest beside them instead of after them.
set_tests_properties(evaluation_interactions PROPERTIES COST 1000)
set_tests_properties(evaluation_simulated_user PROPERTIES COST 900)
