# The Python module's pytest suite, one ctest per file, run by Debian's python3 (the interpreter the
# module is built for) with PYTHONPATH at the build's package, so it never depends on a ballast.pth.
# Under the sanitizers (BALLAST_SANITIZE) the module is instrumented, and a Python that is not must
# load the ASan runtime first: LD_PRELOAD names it; leak detection is off for the python process
# (CPython keeps its objects until exit by design; the C++ suites check leaks); long runs are shortened.
set(env
  "PYTHONPATH=${BALLAST_PYTHON_PACKAGE_ROOT}"
  "PYTHONDONTWRITEBYTECODE=1"
  "BALLAST_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
  "BALLAST_EXE=$<TARGET_FILE:ballast>"
  "BALLAST_VERSION=${PROJECT_VERSION}"
  "BALLAST_PYTHON_PACKAGE_ROOT=${BALLAST_PYTHON_PACKAGE_ROOT}")
if(BALLAST_SANITIZE)
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so OUTPUT_VARIABLE asan_runtime
                  OUTPUT_STRIP_TRAILING_WHITESPACE COMMAND_ERROR_IS_FATAL ANY)
  # libstdc++ right after it: ASan's __cxa_throw interceptor binds the real one when the runtime starts,
  # and python itself does not link libstdc++, so without it the module's first throw aborts.
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libstdc++.so OUTPUT_VARIABLE cxx_runtime
                  OUTPUT_STRIP_TRAILING_WHITESPACE COMMAND_ERROR_IS_FATAL ANY)
  list(APPEND env "LD_PRELOAD=${asan_runtime}:${cxx_runtime}" "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1" "BALLAST_SANITIZED=1")
endif()
if(BALLAST_PYTHON_PTH)
  # The interpreters the build pointed at the package (test_import.py runs them without PYTHONPATH).
  list(JOIN BALLAST_PTH_PYTHONS ":" pythons)
  list(APPEND env "BALLAST_PTH_PYTHONS=${pythons}")
endif()

foreach(name IN ITEMS geom shapegen scene simulation runs examples import)
  add_test(NAME python_${name}
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_${name}.py
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(python_${name} PROPERTIES ENVIRONMENT "${env}")
endforeach()
