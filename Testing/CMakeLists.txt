find_package(GTest REQUIRED)
include(GoogleTest)

# Sanitizer builds (MESHSEG_SANITIZERS, .ci/sanitize): the interpreter is not instrumented, so
# the AddressSanitizer runtime (and libstdc++, whose exception functions ASan must find at start)
# is preloaded for the Python tests. Leak checking is off where the process is not ours to the end:
# Python and numpy keep their objects at exit, and Mesa's and Qt's libraries unloaded at exit leave
# blocks LeakSanitizer cannot name. Leaks are checked in the C++ tests and the benchmark smoke test.
set(MESHSEG_SANITIZED_PYTHON_ENVIRONMENT)
set(MESHSEG_SANITIZED_MEMORY_PYTHON_ENVIRONMENT)
set(MESHSEG_SANITIZED_GUI_ENVIRONMENT)
if(MESHSEG_SANITIZERS)
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so
                  OUTPUT_VARIABLE MESHSEG_LIBASAN OUTPUT_STRIP_TRAILING_WHITESPACE)
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libstdc++.so
                  OUTPUT_VARIABLE MESHSEG_LIBSTDCXX OUTPUT_STRIP_TRAILING_WHITESPACE)
  set(MESHSEG_NO_LEAK_CHECK "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1:strict_init_order=1")
  set(MESHSEG_SANITIZED_PYTHON_ENVIRONMENT "LD_PRELOAD=${MESHSEG_LIBASAN}:${MESHSEG_LIBSTDCXX}" "${MESHSEG_NO_LEAK_CHECK}")
  # For the Python tests that compare their resident memory over rounds: ASan's quarantine keeps
  # up to 256 MB of freed blocks resident, which they would see as growth (the bad-input corpus'
  # mesh reader: 576 -> 814 -> 822 -> 589 -> 829 MB over five rounds, flat with 8 MB); 8 MB still
  # catches a use of a block freed shortly before.
  set(MESHSEG_SANITIZED_MEMORY_PYTHON_ENVIRONMENT "LD_PRELOAD=${MESHSEG_LIBASAN}:${MESHSEG_LIBSTDCXX}"
      "${MESHSEG_NO_LEAK_CHECK}:quarantine_size_mb=8")
  set(MESHSEG_SANITIZED_GUI_ENVIRONMENT "${MESHSEG_NO_LEAK_CHECK}")
endif()

add_subdirectory(Data)
add_subdirectory(Benchmarks)
add_subdirectory(Cxx)
if(MESHSEG_BUILD_GUI)
  add_subdirectory(Gui)
endif()
if(MESHSEG_BUILD_PYTHON)
  add_subdirectory(Python)
  add_subdirectory(Evaluation)
endif()
