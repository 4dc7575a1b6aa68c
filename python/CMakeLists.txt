# The Python module `hunt` (docs/python.md): the compiled part `hunt._hunt` (pybind11, from
# Debian's pybind11-dev) and the pure-Python package around it (python/hunt/). The build lays
# the package out in BUILD/python/hunt/, so PYTHONPATH=BUILD/python imports it from the build
# tree; `cmake --install` puts the same files under PREFIX/${HUNT_PYTHON_INSTALL_DIR}/hunt.

# Debian's interpreter, not the first `python3` on PATH (on these machines a pyenv shim
# without numpy): the module is built for, and tested with, this one.
set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python interpreter hunt's module is built for")
set(PYBIND11_FINDPYTHON ON)
find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.6 CONFIG REQUIRED)

# Where Debian's python3 looks for packages under /usr (for another prefix, add
# PREFIX/lib/python3/dist-packages to PYTHONPATH).
set(HUNT_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE STRING
    "Directory under the install prefix that receives the Python package `hunt`")

file(GLOB HUNT_PY_SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# NO_EXTRAS: no link-time optimisation (it would compile the module's code differently from
# the `hunt` binary's, and it doubles the link time).
pybind11_add_module(_hunt MODULE NO_EXTRAS ${HUNT_PY_SRC})
# hunt_experiments: `hunt.batch` runs `hunt batch`'s own code in-process, so that strategies
# registered from Python are known to the sweep's episodes; hunt_render for Simulation.render().
target_link_libraries(_hunt PRIVATE hunt_experiments hunt_render)
set_target_properties(_hunt PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/hunt
  CXX_VISIBILITY_PRESET hidden)

# The pure-Python part, copied next to the compiled module in the build tree.
file(GLOB HUNT_PY_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/hunt/*.py)
set(HUNT_PY_COPIES "")
foreach(f ${HUNT_PY_FILES})
  get_filename_component(n ${f} NAME)
  add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/hunt/${n}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${f} ${CMAKE_CURRENT_BINARY_DIR}/hunt/${n}
    DEPENDS ${f} VERBATIM)
  list(APPEND HUNT_PY_COPIES ${CMAKE_CURRENT_BINARY_DIR}/hunt/${n})
endforeach()
add_custom_target(hunt_python ALL DEPENDS _hunt ${HUNT_PY_COPIES})

# Installed, the module finds the layers' libraries beside itself (pip's layout, below) or
# relative to itself (cmake --install's).
file(RELATIVE_PATH HUNT_PY_TO_LIB /${HUNT_PYTHON_INSTALL_DIR}/hunt /${CMAKE_INSTALL_LIBDIR})
set_target_properties(_hunt PROPERTIES INSTALL_RPATH "$ORIGIN;$ORIGIN/${HUNT_PY_TO_LIB}")
install(TARGETS _hunt LIBRARY DESTINATION ${HUNT_PYTHON_INSTALL_DIR}/hunt)
install(FILES ${HUNT_PY_FILES} DESTINATION ${HUNT_PYTHON_INSTALL_DIR}/hunt)
# `pip install .` (setup.py): the package with the layers' libraries beside the module, under
# PREFIX/hunt; only installed when this component is asked for.
install(TARGETS _hunt LIBRARY DESTINATION hunt COMPONENT python_package EXCLUDE_FROM_ALL)
install(FILES ${HUNT_PY_FILES} DESTINATION hunt COMPONENT python_package EXCLUDE_FROM_ALL)
install(TARGETS hunt_engine hunt_output hunt_io hunt_recording hunt_experiments hunt_render
        LIBRARY DESTINATION hunt NAMELINK_SKIP COMPONENT python_package EXCLUDE_FROM_ALL)

if(HUNT_BUILD_TESTS)
  # tests/python/ under Debian's pytest, against the build tree's package; the source tree (the
  # shipped worlds), the `hunt` binary (the CLI comparisons) and the build tree with cmake (the
  # install test) are passed in the environment.
  add_test(NAME python_module
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/tests/python
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set(HUNT_PY_TEST_ENV PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR} HUNT_SOURCE_DIR=${PROJECT_SOURCE_DIR}
      HUNT_EXE=$<TARGET_FILE:hunt> HUNT_BUILD_DIR=${PROJECT_BINARY_DIR} HUNT_CMAKE=${CMAKE_COMMAND}
      PYTHONDONTWRITEBYTECODE=1)
  if(HUNT_SANITIZE)
    # The interpreter is not instrumented: the sanitizer runtimes are preloaded so they come
    # first, and leak checking is off (what the interpreter keeps at exit is not ours to judge).
    if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
      # clang's shared ASan runtime carries UBSan's handlers (and the coverage callbacks of
      # the fuzz-instrumented libraries) too.
      execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libclang_rt.asan-x86_64.so
                      OUTPUT_VARIABLE HUNT_ASAN_RT OUTPUT_STRIP_TRAILING_WHITESPACE)
      set(HUNT_SANITIZER_PRELOAD "${HUNT_ASAN_RT}")
    else()
      execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so
                      OUTPUT_VARIABLE HUNT_ASAN_RT OUTPUT_STRIP_TRAILING_WHITESPACE)
      execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libubsan.so
                      OUTPUT_VARIABLE HUNT_UBSAN_RT OUTPUT_STRIP_TRAILING_WHITESPACE)
      set(HUNT_SANITIZER_PRELOAD "${HUNT_ASAN_RT}:${HUNT_UBSAN_RT}")
    endif()
    list(APPEND HUNT_PY_TEST_ENV "LD_PRELOAD=${HUNT_SANITIZER_PRELOAD}" ASAN_OPTIONS=detect_leaks=0)
  endif()
  set_tests_properties(python_module PROPERTIES TIMEOUT 900 ENVIRONMENT "${HUNT_PY_TEST_ENV}")
endif()
