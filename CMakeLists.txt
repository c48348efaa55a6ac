cmake_minimum_required(VERSION 3.20)
# C is enabled as well as CXX: ITK's HDF5 configuration checks need a C compiler.
project(MeshSegmentation VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(BUILD_TESTING "Build the CTest tests" ON)
option(MESHSEG_BUILD_GUI "Build the Qt widgets, the module plugin and the host application" ON)
option(MESHSEG_BUILD_PYTHON "Build the meshseg Python module" ON)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(MESHSEG_PYTHON_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
set(BUILD_SHARED_LIBS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_CXX_VISIBILITY_PRESET hidden)
set(CMAKE_VISIBILITY_INLINES_HIDDEN ON)
include(GenerateExportHeader)

find_package(OpenMesh REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(ZLIB REQUIRED)
find_package(VTK 9 REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonExecutionModel CommonMisc
  FiltersCore FiltersGeneral ImagingStencil IOCore IOGeometry IOLegacy IOPLY IOXML IOXMLParser)
find_package(ITK 5 REQUIRED COMPONENTS
  ITKCommon ITKIOImageBase ITKIONRRD ITKIONIFTI ITKIOMeta ITKIOGDCM ITKImageGrid ITKSmoothing ITKImageFeature ITKAnisotropicSmoothing
  ITKPDEDeformableRegistration ITKRegionGrowing ITKLevelSets ITKLabelMap ITKMathematicalMorphology)
include(${ITK_USE_FILE})

option(MESHSEG_FUZZERS "Build only the readers and their libFuzzer targets (clang; see .ci/fuzz)" OFF)
if(MESHSEG_FUZZERS)
  # Every object of the readers instrumented for libFuzzer, AddressSanitizer and UBSan.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined)
  # Debian's ITK 5.2 was configured with GCC and its compiler check refuses clang: clang is shown
  # to ITK's headers as the GCC 4.9 it is compatible with (only in this test build).
  add_compile_options(-U__clang__ -U__GNUC_MINOR__ -D__GNUC_MINOR__=9 -Wno-builtin-macro-redefined)
  add_link_options(-fsanitize=address,undefined)
  find_package(Python COMPONENTS Interpreter REQUIRED)
  enable_testing()
  add_subdirectory(MRML)
  add_subdirectory(Testing/Fuzz)
  return()
endif()

option(MESHSEG_SANITIZERS "Instrument everything with AddressSanitizer and UBSan (see .ci/sanitize)" OFF)
if(MESHSEG_SANITIZERS)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

add_subdirectory(MRML)
add_subdirectory(Logic)

if(MESHSEG_BUILD_GUI)
  find_package(Qt5 5.15 REQUIRED COMPONENTS Widgets Concurrent Test)
  find_package(VTK 9 REQUIRED COMPONENTS GUISupportQt RenderingOpenGL2 RenderingCore InteractionStyle CommonColor)
  set(MESHSTUDIO_PLUGIN_DIRECTORY ${CMAKE_BINARY_DIR}/bin/plugins)
  add_subdirectory(Host)
  add_subdirectory(Widgets)
  add_subdirectory(MeshSegmentation)
endif()

if(BUILD_TESTING)
  enable_testing()
  add_subdirectory(Testing)
endif()
