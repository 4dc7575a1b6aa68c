# libFuzzer targets (scripts/fuzz.sh builds and runs them; configure preset `fuzz`). The
# project's libraries are compiled here with the fuzzer's coverage and AddressSanitizer +
# UBSan, float-cast-overflow included (not part of -fsanitize=undefined), and every report is
# fatal (-fno-sanitize-recover=all), so a finding stops the run with the input that caused it.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "HUNT_BUILD_FUZZ needs clang (libFuzzer): configure with the `fuzz` preset "
                      "or -DCMAKE_CXX_COMPILER=clang++-14")
endif()

set(HUNT_FUZZ_SANITIZERS address,undefined,float-cast-overflow)
set(HUNT_FUZZ_FLAGS -fsanitize=fuzzer-no-link,${HUNT_FUZZ_SANITIZERS} -fno-sanitize-recover=all
                    -fno-omit-frame-pointer -g)
foreach(lib ${HUNT_LAYERS})
  target_compile_options(${lib} PRIVATE ${HUNT_FUZZ_FLAGS})
  # Whatever links an instrumented library (the fuzz targets, and `hunt` itself if it is built
  # here) needs the sanitizer runtimes.
  target_link_options(${lib} INTERFACE -fsanitize=${HUNT_FUZZ_SANITIZERS})
endforeach()

# One target per input the project reads: fuzz/<name>_fuzz.cpp → hunt_fuzz_<name>, with its
# seed corpus in fuzz/corpus/<name>/.
file(GLOB HUNT_FUZZ_SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_fuzz.cpp)
set(HUNT_FUZZ_TARGETS "")
foreach(src ${HUNT_FUZZ_SRC})
  get_filename_component(name ${src} NAME_WE)
  string(REGEX REPLACE "_fuzz$" "" name "${name}")
  add_executable(hunt_fuzz_${name} ${src})
  target_compile_options(hunt_fuzz_${name} PRIVATE ${HUNT_FUZZ_FLAGS})
  target_link_options(hunt_fuzz_${name} PRIVATE -fsanitize=fuzzer,${HUNT_FUZZ_SANITIZERS})
  target_link_libraries(hunt_fuzz_${name} PRIVATE hunt_experiments hunt_render)
  if(name STREQUAL "view_page")  # the page builder, and zlib to inflate its chunks
    target_link_libraries(hunt_fuzz_${name} PRIVATE hunt_viewer ZLIB::ZLIB)
  endif()
  target_compile_definitions(hunt_fuzz_${name} PRIVATE HUNT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_include_directories(hunt_fuzz_${name} PRIVATE ${PROJECT_SOURCE_DIR})
  list(APPEND HUNT_FUZZ_TARGETS hunt_fuzz_${name})
endforeach()
add_custom_target(hunt_fuzz DEPENDS ${HUNT_FUZZ_TARGETS})
