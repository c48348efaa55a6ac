# The synthetic demo data set, generated (never downloaded) by `meshseg demo-data` before the
# tests that read it (CTest fixture "demo_data").
set(MESHSEG_TEST_DATA_DIR ${CMAKE_BINARY_DIR}/Testing/Data/demo CACHE INTERNAL "generated demo data")
add_test(NAME demo_data_generate COMMAND meshseg demo-data ${MESHSEG_TEST_DATA_DIR})
set_tests_properties(demo_data_generate PROPERTIES FIXTURES_SETUP demo_data)
