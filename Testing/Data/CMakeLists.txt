# The synthetic demo data set, generated (never downloaded) by `meshseg demo-data` before the
# tests that read it (CTest fixture "demo_data").
set(MESHSEG_TEST_DATA_DIR ${CMAKE_BINARY_DIR}/Testing/Data/demo CACHE INTERNAL "generated demo data")
add_test(NAME demo_data_generate COMMAND meshseg demo-data ${MESHSEG_TEST_DATA_DIR})
set_tests_properties(demo_data_generate PROPERTIES FIXTURES_SETUP demo_data)

# The segmentation fixtures (3D Slicer's .seg.nrrd and an ITK-SNAP labelmap), written from the
# specification by Testing/Data/segmentations/make_segmentation_fixtures.py (CTest fixture
# "segmentation_fixtures"; the Python tests write their own).
set(MESHSEG_SEGMENTATION_FIXTURES_DIR ${CMAKE_BINARY_DIR}/Testing/Data/segmentations CACHE INTERNAL "segmentation fixtures")
add_test(NAME segmentation_fixtures_generate
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/segmentations/make_segmentation_fixtures.py
          ${MESHSEG_SEGMENTATION_FIXTURES_DIR})
set_tests_properties(segmentation_fixtures_generate PROPERTIES FIXTURES_SETUP segmentation_fixtures)
