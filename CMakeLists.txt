cmake_minimum_required(VERSION 3.25)
project(hunt VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG")
# The engine layers are compiled into the shared libhunt_sim (below), so everything is position independent.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
include(GNUInstallDirs)

option(HUNT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(HUNT_BUILD_TESTS "Build the GoogleTest suite" ON)
option(HUNT_BUILD_BENCH "Build the Google Benchmark programs (bench/)" ON)
option(HUNT_BUILD_FUZZ "Build the libFuzzer targets (fuzz/; needs clang: preset `fuzz`)" OFF)
option(HUNT_BUILD_PYTHON "Build the Python module `hunt` (python/; pybind11, Debian's /usr/bin/python3)" ON)
# Precompiled headers speed a clean build (CI's) but defeat ccache, which then misses on
# every file: off by default when ccache is the compiler launcher.
if(CMAKE_CXX_COMPILER_LAUNCHER MATCHES "ccache")
  set(HUNT_PCH_DEFAULT OFF)
else()
  set(HUNT_PCH_DEFAULT ON)
endif()
option(HUNT_PCH "Precompile the Standard Library and Eigen headers (a clean build takes a fifth less)"
       ${HUNT_PCH_DEFAULT})

# -ffp-contract=off: fused multiply-adds would change results between machines
# (the same seed must give the same bytes everywhere); never -march=native, for the same reason.
add_compile_options(-Wall -Wextra -Wpedantic -ffp-contract=off)
# -O1 keeps the sanitizer run several times faster than -O0 with usable stacks;
# float-cast-overflow is not part of -fsanitize=undefined and catches float->int overflow.
if(HUNT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined,float-cast-overflow -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined,float-cast-overflow)
  add_link_options(-fsanitize=address,undefined,float-cast-overflow)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(box2d 2.4 CONFIG REQUIRED)
find_package(yaml-cpp CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
# OSMesa has no CMake module, so pkg-config finds it. Never link libGL beside it: libOSMesa exports the
# gl* functions itself, and with both linked nothing draws.
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(PNG REQUIRED)
find_package(ZLIB REQUIRED)
find_package(Freetype REQUIRED)

# One library per layer; each directory's sources are globbed so adding a file needs no
# CMake edit. Dependencies run one way: core <- physics, strategies, render <- sim <- apps.
file(GLOB_RECURSE HUNT_CORE_SRC CONFIGURE_DEPENDS core/*.cpp)
add_library(hunt_core STATIC ${HUNT_CORE_SRC})
# include/hunt/: the public vocabulary (views, commands, strategy interfaces, the world) that
# strategies outside this tree build against; the layers' own headers are found from the root.
target_include_directories(hunt_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hunt_core PUBLIC Eigen3::Eigen PRIVATE yaml-cpp)

file(GLOB_RECURSE HUNT_PHYSICS_SRC CONFIGURE_DEPENDS physics/*.cpp)
add_library(hunt_physics STATIC ${HUNT_PHYSICS_SRC})
target_link_libraries(hunt_physics PUBLIC hunt_core PRIVATE box2d::box2d)

file(GLOB_RECURSE HUNT_STRATEGIES_SRC CONFIGURE_DEPENDS strategies/*.cpp)
add_library(hunt_strategies STATIC ${HUNT_STRATEGIES_SRC})
target_link_libraries(hunt_strategies PUBLIC hunt_core)

# render/: the only place that includes GL.
file(GLOB_RECURSE HUNT_RENDER_SRC CONFIGURE_DEPENDS render/*.cpp)
add_library(hunt_render STATIC ${HUNT_RENDER_SRC})
target_link_libraries(hunt_render PUBLIC hunt_core
                      PRIVATE PkgConfig::OSMESA PNG::PNG ZLIB::ZLIB Freetype::Freetype Threads::Threads)
target_compile_definitions(hunt_render PRIVATE GL_GLEXT_PROTOTYPES
                           HUNT_FONT_DIR="/usr/share/fonts/truetype/dejavu")

# sim/: the library layer (include/hunt/episode.h, registry.h, world.h). One shared library that carries
# the engine layers' objects, so Box2D, yaml-cpp and GL stay inside it: a project that links hunt::sim
# needs Eigen (public: include/hunt/geometry.h) and nothing else. Every layer above links it, never
# the static layers beside it, so there is one copy of the engine (and of the strategy registry).
file(GLOB_RECURSE HUNT_SIM_SRC CONFIGURE_DEPENDS sim/*.cpp)
add_library(hunt_sim SHARED ${HUNT_SIM_SRC}
            $<TARGET_OBJECTS:hunt_core> $<TARGET_OBJECTS:hunt_physics>
            $<TARGET_OBJECTS:hunt_strategies> $<TARGET_OBJECTS:hunt_render>)
add_library(hunt::sim ALIAS hunt_sim)
set_target_properties(hunt_sim PROPERTIES EXPORT_NAME sim VERSION ${PROJECT_VERSION}
                      SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
target_include_directories(hunt_sim PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# The static layers only for their usage requirements and private dependencies: their objects are
# already in the library, so nothing of the archives is linked a second time.
target_link_libraries(hunt_sim PUBLIC Eigen3::Eigen
                      PRIVATE hunt_core hunt_physics hunt_strategies hunt_render
                              nlohmann_json::nlohmann_json Threads::Threads)

file(GLOB_RECURSE HUNT_APP_SRC CONFIGURE_DEPENDS apps/*.cpp)
list(FILTER HUNT_APP_SRC EXCLUDE REGEX ".*/apps/main\\.cpp$")
add_library(hunt_app STATIC ${HUNT_APP_SRC})
target_link_libraries(hunt_app PUBLIC hunt_sim
                      PRIVATE CLI11::CLI11 nlohmann_json::nlohmann_json Threads::Threads yaml-cpp)
# A batch's sweep fingerprint includes the version (apps/sweep_identity.cpp); set on that one
# file so a version bump recompiles only it.
set_source_files_properties(apps/sweep_identity.cpp PROPERTIES
                            COMPILE_DEFINITIONS "HUNT_VERSION=\"${PROJECT_VERSION}\"")

# `hunt view`: the page's script, style and templates (apps/view/) compiled in as string
# literals (cmake/embed_assets.cmake writes view_assets.h), and zlib for its compressed steps.
set(HUNT_VIEW_ASSETS kRunHtml=apps/view/run.html kBatchHtml=apps/view/batch.html
    kViewCss=apps/view/view.css kRunJs=apps/view/run.js kBatchJs=apps/view/batch.js)
set(HUNT_VIEW_INPUTS "")
set(HUNT_VIEW_DEPENDS "")
foreach(a ${HUNT_VIEW_ASSETS})
  string(REGEX REPLACE "^[^=]*=" "" f "${a}")
  string(REGEX REPLACE "=.*$" "" n "${a}")
  list(APPEND HUNT_VIEW_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${f})
  if(HUNT_VIEW_INPUTS)
    string(APPEND HUNT_VIEW_INPUTS "|")
  endif()
  string(APPEND HUNT_VIEW_INPUTS "${n}=${CMAKE_CURRENT_SOURCE_DIR}/${f}")
endforeach()
set(HUNT_VIEW_HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/apps/view_assets.h)
add_custom_command(OUTPUT ${HUNT_VIEW_HEADER}
  COMMAND ${CMAKE_COMMAND} -DOUT=${HUNT_VIEW_HEADER} "-DINPUTS=${HUNT_VIEW_INPUTS}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_assets.cmake
  DEPENDS ${HUNT_VIEW_DEPENDS} ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_assets.cmake
  COMMENT "Embedding apps/view/ into view_assets.h" VERBATIM)
target_sources(hunt_app PRIVATE ${HUNT_VIEW_HEADER})
target_include_directories(hunt_app PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(hunt_app PRIVATE ZLIB::ZLIB)

# Nearly every file includes Eigen (include/hunt/geometry.h) and the same Standard Library headers; parsing
# them once per layer instead of once per file is most of a clean build's time (CI builds twice).
set(HUNT_PCH_HEADERS <Eigen/Core> <algorithm> <cmath> <cstdint> <filesystem> <fstream> <functional>
    <map> <memory> <optional> <regex> <set> <sstream> <stdexcept> <string> <unordered_map> <vector>)
if(HUNT_PCH)
  target_precompile_headers(hunt_core PRIVATE ${HUNT_PCH_HEADERS})
  foreach(t hunt_physics hunt_strategies hunt_render hunt_sim hunt_app)
    target_precompile_headers(${t} REUSE_FROM hunt_core)
  endforeach()
endif()

add_executable(hunt apps/main.cpp)
target_link_libraries(hunt PRIVATE hunt_app)
set_target_properties(hunt PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

# `cmake --install BUILD --prefix P`: include/hunt/*.h, libhunt_sim, the hunt binary and
# lib/cmake/hunt/hunt-config.cmake, so that another project does find_package(hunt CONFIG REQUIRED)
# and links hunt::sim (examples/custom_strategy/, tests/install/install_test.sh).
install(DIRECTORY include/hunt DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.h")
install(TARGETS hunt_sim EXPORT hunt-targets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS hunt RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(EXPORT hunt-targets NAMESPACE hunt:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/hunt)
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/hunt-config.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/hunt-config.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/hunt)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/hunt-config-version.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/hunt-config.cmake ${CMAKE_CURRENT_BINARY_DIR}/hunt-config-version.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/hunt)

if(HUNT_BUILD_TESTS)
  enable_testing()
  find_package(GTest CONFIG REQUIRED)
  include(GoogleTest)
  # One test program per layer (tests/<layer>/*.cpp → test_<layer>) and one per
  # sub-directory (tests/<layer>/<family>/*.cpp → test_<layer>_<family>), so a family's
  # tests build and run on their own.
  function(hunt_add_test_program name)
    add_executable(${name} ${ARGN})
    target_link_libraries(${name} PRIVATE hunt_app GTest::gtest_main GTest::gmock
                          nlohmann_json::nlohmann_json box2d::box2d yaml-cpp)
    target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/tests)
    target_compile_definitions(${name} PRIVATE
      HUNT_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
      HUNT_EXE="$<TARGET_FILE:hunt>")
    add_dependencies(${name} hunt)
    if(HUNT_PCH)
      # Test programs share one precompiled GoogleTest + library set (the first one builds it).
      if(TARGET test_core AND NOT name STREQUAL "test_core")
        target_precompile_headers(${name} REUSE_FROM test_core)
      else()
        target_precompile_headers(${name} PRIVATE ${HUNT_PCH_HEADERS} <gtest/gtest.h> <gmock/gmock.h>)
      endif()
    endif()
    if(HUNT_SANITIZE)
      # Under the sanitizers a process start is costly and the figure tests share the runs
      # they draw within one process, so each program runs as a few gtest shards instead
      # of a process per test (a failure still prints the failing test's output).
      # The long programs get more shards and a COST (seconds a shard takes, measured), so
      # ctest starts them first and both jobs stay busy to the end, even on a fresh tree
      # with no timings of its own yet.
      set(shards 2)
      set(cost 5)
      if(DEFINED HUNT_SANITIZE_SHARDS_${name})
        list(GET HUNT_SANITIZE_SHARDS_${name} 0 shards)
        list(GET HUNT_SANITIZE_SHARDS_${name} 1 cost)
      endif()
      math(EXPR last "${shards} - 1")
      foreach(shard RANGE 0 ${last})
        add_test(NAME ${name}.shard${shard} COMMAND ${name} --gtest_brief=1
                 WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
        set_tests_properties(${name}.shard${shard} PROPERTIES TIMEOUT 1500 COST ${cost}
          ENVIRONMENT "GTEST_TOTAL_SHARDS=${shards};GTEST_SHARD_INDEX=${shard}")
      endforeach()
    else()
      gtest_discover_tests(${name} WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
                           DISCOVERY_TIMEOUT 60)
    endif()
  endfunction()
  # Under the sanitizers: shards and seconds per shard of the long programs (others: 2, 5).
  set(HUNT_SANITIZE_SHARDS_test_render 6 25)
  set(HUNT_SANITIZE_SHARDS_test_apps_batch 4 20)
  set(HUNT_SANITIZE_SHARDS_test_apps 4 17)
  set(HUNT_SANITIZE_SHARDS_test_apps_output_safety 2 12)
  set(HUNT_SANITIZE_SHARDS_test_strategies_bcsla 2 8)
  # `hunt view` in a real browser: headless Chromium driven by puppeteer-core (installed by
  # scripts/setup.sh into tests/browser/node_modules). A missing one fails the test (it is
  # never skipped: the setup installs them).
  find_program(HUNT_NODE node)
  if(HUNT_NODE)
    add_test(NAME browser_view
             COMMAND ${HUNT_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/tests/browser/view_test.mjs
                     --hunt $<TARGET_FILE:hunt> --source ${CMAKE_CURRENT_SOURCE_DIR})
    set_tests_properties(browser_view PROPERTIES TIMEOUT 300 COST 30)
  else()
    add_test(NAME browser_view COMMAND sh -c "echo 'browser_view: no node on PATH (run scripts/setup.sh)'; exit 1")
  endif()
  # The docs' tables are `hunt stats --table md` of fresh runs of the shipped sweeps
  # (scripts/docs_tables.sh); a difference fails. Release only: it runs some 4000 episodes.
  if(NOT HUNT_SANITIZE)
    add_test(NAME docs_tables
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/docs_tables.sh --check
                     --hunt $<TARGET_FILE:hunt> --jobs 2)
    set_tests_properties(docs_tables PROPERTIES TIMEOUT 1200)
    # Every yaml and sh example of README.md and docs/*.md runs as written (tests/docs/), and
    # the checker itself fails on broken examples.
    add_test(NAME docs_examples COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/tests/docs/docs_examples.py
             --build ${CMAKE_CURRENT_BINARY_DIR} --jobs 2)
    add_test(NAME docs_examples_checker COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/tests/docs/docs_examples.py
             --self-test --build ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(docs_examples PROPERTIES TIMEOUT 300 COST 40)
  endif()
  # Every decision label the sources and docs cite is defined in docs/decisions.md, and no
  # comment cites the restated specifications; the _checker run proves each rule can fail.
  add_test(NAME decision_labels COMMAND /usr/bin/python3
           ${CMAKE_CURRENT_SOURCE_DIR}/tests/docs/test_decision_labels.py --root ${CMAKE_CURRENT_SOURCE_DIR})
  add_test(NAME decision_labels_checker COMMAND /usr/bin/python3
           ${CMAKE_CURRENT_SOURCE_DIR}/tests/docs/test_decision_labels.py --self-test)
  foreach(layer core physics strategies render sim apps)
    file(GLOB T_SRC CONFIGURE_DEPENDS tests/${layer}/*.cpp)
    if(T_SRC)
      hunt_add_test_program(test_${layer} ${T_SRC})
    endif()
    file(GLOB T_SUBDIRS LIST_DIRECTORIES true CONFIGURE_DEPENDS tests/${layer}/*)
    foreach(sub ${T_SUBDIRS})
      if(IS_DIRECTORY ${sub})
        get_filename_component(sub_name ${sub} NAME)
        file(GLOB_RECURSE S_SRC CONFIGURE_DEPENDS ${sub}/*.cpp)
        if(S_SRC)
          hunt_add_test_program(test_${layer}_${sub_name} ${S_SRC})
        endif()
      endif()
    endforeach()
  endforeach()
endif()

if(HUNT_BUILD_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    file(GLOB HUNT_BENCH_SRC CONFIGURE_DEPENDS bench/*.cpp)
    if(HUNT_BENCH_SRC)
      add_executable(hunt_bench ${HUNT_BENCH_SRC})
      target_link_libraries(hunt_bench PRIVATE hunt_app box2d::box2d benchmark::benchmark)
      target_compile_definitions(hunt_bench PRIVATE HUNT_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
    endif()
  endif()
endif()

if(HUNT_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()

if(HUNT_BUILD_PYTHON)
  add_subdirectory(python)
endif()
