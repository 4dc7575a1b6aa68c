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
# The layers are shared libraries (below), and the static ones are linked into the Python module:
# everything is position independent.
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

# One library per layer, dependencies running one way (docs/architecture.md):
#   engine (engine/ physics/ strategies/) <- io/ <- recording/ <- experiments/
#   output/ (beside the engine)                  <- render/ <- viewer/, figures/ <- apps/
# The libraries a program outside this tree links (hunt::engine, hunt::io, hunt::output,
# hunt::recording, hunt::experiments, hunt::render) are shared, so each has one copy of its state
# (the strategy registry lives in the engine); viewer/, figures/ and apps/ are static parts of the
# command line. Each directory's sources are globbed, so adding a file needs no CMake edit.
# include/hunt/version.h: the version and plugin API, from project() above (a generated public
# header, installed with the others).
set(HUNT_GENERATED_INCLUDE ${CMAKE_CURRENT_BINARY_DIR}/generated/include)
configure_file(cmake/version.h.in ${HUNT_GENERATED_INCLUDE}/hunt/version.h @ONLY)

function(hunt_layer name type)
  set(srcs "")
  foreach(dir ${ARGN})
    file(GLOB_RECURSE d CONFIGURE_DEPENDS ${dir}/*.cpp)
    list(APPEND srcs ${d})
  endforeach()
  list(FILTER srcs EXCLUDE REGEX ".*/apps/main\\.cpp$")
  add_library(${name} ${type} ${srcs})
  target_include_directories(${name} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<BUILD_INTERFACE:${HUNT_GENERATED_INCLUDE}>
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  if(type STREQUAL "SHARED")
    string(REGEX REPLACE "^hunt_" "" export_name "${name}")
    add_library(hunt::${export_name} ALIAS ${name})
    # Installed side by side, each finds the layers below it next to itself.
    set_target_properties(${name} PROPERTIES EXPORT_NAME ${export_name} VERSION ${PROJECT_VERSION}
                          SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}
                          INSTALL_RPATH "$ORIGIN")
  endif()
endfunction()

# The engine: the loop, state, sensing, episodes, Box2D (physics/, the only place that includes
# it) and the strategies. Headless: no YAML, no GL, no PNG or fonts (tests/engine checks its
# dynamic dependencies).
hunt_layer(hunt_engine SHARED engine physics strategies)
# Private dependencies stay inside the shared layers: a program that links them needs Eigen only.
# dlopen (engine/plugin_loader.cpp) is in the C library itself on Debian 12's glibc.
target_link_libraries(hunt_engine PUBLIC Eigen3::Eigen
                      PRIVATE box2d::box2d nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS})

# The output discipline: atomic files, locks, hidden temporary names, staged directories, budgets.
hunt_layer(hunt_output SHARED output)
# Eigen only for the precompiled header it shares with the other layers (HUNT_PCH, on without
# ccache): its first line is <Eigen/Core>, and a fresh build otherwise stops at it.
target_link_libraries(hunt_output PRIVATE Threads::Threads Eigen3::Eigen)

# World and sweep files: YAML in, a checked WorldSpec / SweepSpec out, and back to YAML.
hunt_layer(hunt_io SHARED io)
target_link_libraries(hunt_io PUBLIC hunt_engine PRIVATE hunt_output yaml-cpp)

# A run's files: trace.csv (written and read back), summary.json, world.yaml, the frame model.
hunt_layer(hunt_recording SHARED recording)
target_link_libraries(hunt_recording PUBLIC hunt_engine hunt_io hunt_output)

# Sweeps: the batch engine, results.csv, sweep identity, aggregate statistics (KM, RMST, paired).
hunt_layer(hunt_experiments SHARED experiments)
target_link_libraries(hunt_experiments PUBLIC hunt_recording
                      PRIVATE nlohmann_json::nlohmann_json Threads::Threads)

# render/: the only place that includes GL: draw lists, the OSMesa and SVG backends, text, scenes,
# plots, frames of a run.
# OSMesa and the GL drawing code (render/gl/) are a module, libhunt_gl.so, that libhunt_render
# dlopens from its own directory the first time something is drawn with GL (render/gl_module.h):
# OSMesa loads LLVM, most of a process's start-up, and a run, a batch or `import hunt` draws nothing.
hunt_layer(hunt_render SHARED render)
file(GLOB HUNT_GL_SRC CONFIGURE_DEPENDS render/gl/*.cpp)
get_target_property(hunt_render_srcs hunt_render SOURCES)
list(FILTER hunt_render_srcs EXCLUDE REGEX ".*/render/gl/[^/]*\\.cpp$")
set_property(TARGET hunt_render PROPERTY SOURCES ${hunt_render_srcs})
target_link_libraries(hunt_render PUBLIC hunt_recording
                      PRIVATE PNG::PNG ZLIB::ZLIB Freetype::Freetype Threads::Threads ${CMAKE_DL_LIBS})
target_compile_definitions(hunt_render PRIVATE HUNT_FONT_DIR="/usr/share/fonts/truetype/dejavu")
add_library(hunt_gl MODULE ${HUNT_GL_SRC})
target_link_libraries(hunt_gl PRIVATE hunt_render PkgConfig::OSMESA)
target_compile_definitions(hunt_gl PRIVATE GL_GLEXT_PROTOTYPES)
set_target_properties(hunt_gl PROPERTIES PREFIX "lib" LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
                      INSTALL_RPATH "$ORIGIN")
# A program that links hunt_render may draw, so each is built with the module (the hunt binary
# here; the bench and the Python module where they are defined).

# `hunt view`: the page builder, with the page's script, style and templates (viewer/assets/)
# compiled in as string literals (cmake/embed_assets.cmake writes view_assets.h), and zlib for
# its compressed steps.
hunt_layer(hunt_viewer STATIC viewer)
pkg_check_modules(NETTLE REQUIRED IMPORTED_TARGET nettle)
target_link_libraries(hunt_viewer PUBLIC hunt_render PRIVATE ZLIB::ZLIB PkgConfig::NETTLE)
set(HUNT_VIEW_ASSETS kHeadHtml=viewer/assets/head.html kRunHtml=viewer/assets/run.html
    kBatchHtml=viewer/assets/batch.html
    kViewCss=viewer/assets/view.css kRunJs=viewer/assets/run.js kBatchJs=viewer/assets/batch.js)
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
set(HUNT_VIEW_HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/viewer/view_assets.h)
add_custom_command(OUTPUT ${HUNT_VIEW_HEADER}
  COMMAND ${CMAKE_COMMAND} -DOUT=${HUNT_VIEW_HEADER} "-DINPUTS=${HUNT_VIEW_INPUTS}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_assets.cmake
  DEPENDS ${HUNT_VIEW_DEPENDS} ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_assets.cmake
  COMMENT "Embedding viewer/assets/ into view_assets.h" VERBATIM)
target_sources(hunt_viewer PRIVATE ${HUNT_VIEW_HEADER})
target_include_directories(hunt_viewer PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)

# The reproduced paper figures (`hunt figures`).
hunt_layer(hunt_figures STATIC figures)
target_link_libraries(hunt_figures PUBLIC hunt_render hunt_experiments PRIVATE ${CMAKE_DL_LIBS})
# Where the shipped worlds are (figures/shipped_worlds.cpp): the installed share/hunt beside an
# installed binary, or this source tree for a binary in this build tree.
file(RELATIVE_PATH HUNT_DATA_FROM_BIN ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_DATADIR}/hunt)
set_source_files_properties(figures/shipped_worlds.cpp PROPERTIES COMPILE_DEFINITIONS
  "HUNT_BUILD_DIR=\"${CMAKE_CURRENT_BINARY_DIR}\";HUNT_SOURCE_DIR=\"${CMAKE_CURRENT_SOURCE_DIR}\";HUNT_DATA_FROM_BIN=\"${HUNT_DATA_FROM_BIN}\"")

# apps/: the command line only (option parsing, dispatch, the *_command glue).
hunt_layer(hunt_cli STATIC apps)
target_link_libraries(hunt_cli PUBLIC hunt_viewer hunt_figures hunt_experiments
                      PRIVATE CLI11::CLI11 nlohmann_json::nlohmann_json Threads::Threads)

# hunt::hunt: every headless layer at once (what a program using the public headers links; frames
# and figures need hunt::render besides).
add_library(hunt_all INTERFACE)
target_link_libraries(hunt_all INTERFACE hunt_engine hunt_output hunt_io hunt_recording hunt_experiments)
set_target_properties(hunt_all PROPERTIES EXPORT_NAME hunt)
add_library(hunt::hunt ALIAS hunt_all)

# Nearly every file includes Eigen (include/hunt/geometry.h) and the same Standard Library headers; parsing
# them once per layer instead of once per file is most of a clean build's time (CI builds twice).
set(HUNT_PCH_HEADERS <Eigen/Core> <algorithm> <cmath> <cstdint> <filesystem> <fstream> <functional>
    <map> <memory> <optional> <regex> <set> <sstream> <stdexcept> <string> <unordered_map> <vector>)
set(HUNT_LAYERS hunt_engine hunt_output hunt_io hunt_recording hunt_experiments hunt_render
    hunt_viewer hunt_figures hunt_cli)
# Each layer its own: one reused from hunt_engine needs the engine's include directories and
# definitions (Eigen's, Box2D's B2_SHARED), which hunt_output lacks (it failed to build) and
# the others only partly have (GCC then ignored it). hunt_output has no Eigen.
if(HUNT_PCH)
  foreach(t ${HUNT_LAYERS})
    if(t STREQUAL "hunt_output")
      set(pch ${HUNT_PCH_HEADERS})
      list(FILTER pch EXCLUDE REGEX "Eigen")
      target_precompile_headers(${t} PRIVATE ${pch})
    else()
      target_precompile_headers(${t} PRIVATE ${HUNT_PCH_HEADERS})
    endif()
  endforeach()
endif()

add_executable(hunt apps/main.cpp)
target_link_libraries(hunt PRIVATE hunt_cli)
add_dependencies(hunt hunt_gl)
set_target_properties(hunt PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

# `cmake --install BUILD --prefix P`: include/hunt/*.h, the layers' shared libraries, the hunt binary and
# lib/cmake/hunt/hunt-config.cmake, so that another project does find_package(hunt CONFIG REQUIRED)
# and links hunt::hunt (examples/custom_strategy/, tests/install/install_test.sh).
install(DIRECTORY include/hunt DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.h")
install(FILES ${HUNT_GENERATED_INCLUDE}/hunt/version.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/hunt)
# The shipped worlds and sweeps, side by side as in the tree (a sweep names ../worlds/...), where
# `hunt figures` looks for them beside an installed binary (../share/hunt/worlds).
install(DIRECTORY worlds sweeps DESTINATION ${CMAKE_INSTALL_DATADIR}/hunt FILES_MATCHING PATTERN "*.yaml")
install(TARGETS hunt_engine hunt_output hunt_io hunt_recording hunt_experiments hunt_render hunt_all
        EXPORT hunt-targets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS hunt_gl LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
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
  # Test plugins (tests/plugins/*.cpp): shared libraries the plugin tests load, each named to
  # the tests by HUNT_TEST_PLUGIN_<NAME> (its path); stride twice, a "rebuilt" plugin of the same
  # name and version that behaves differently.
  set(HUNT_TEST_PLUGINS "")
  foreach(p no_entry other_api throws builtin_name registers_nothing stride1 stride2)
    string(REGEX REPLACE "[12]$" "" src ${p})
    add_library(test_plugin_${p} MODULE tests/plugins/${src}.cpp)
    target_link_libraries(test_plugin_${p} PRIVATE hunt_all)
    if(src STREQUAL "stride")
      string(REGEX REPLACE "^stride" "" ahead ${p})
      target_compile_definitions(test_plugin_${p} PRIVATE STRIDE_AHEAD=${ahead})
    endif()
    string(TOUPPER ${p} P)
    list(APPEND HUNT_TEST_PLUGINS test_plugin_${p})
    list(APPEND HUNT_TEST_PLUGIN_DEFS "HUNT_TEST_PLUGIN_${P}=\"$<TARGET_FILE:test_plugin_${p}>\"")
  endforeach()
  # One test program per layer (tests/<layer>/*.cpp → test_<layer>) and one per
  # sub-directory (tests/<layer>/<family>/*.cpp → test_<layer>_<family>), so a family's
  # tests build and run on their own.
  function(hunt_add_test_program name)
    add_executable(${name} ${ARGN})
    # hunt_engine before box2d: the loader then finds the engine's free b2Timer first, as in
    # the hunt binary (physics/box2d_timers.cpp).
    target_link_libraries(${name} PRIVATE hunt_cli hunt_engine GTest::gtest_main GTest::gmock
                          nlohmann_json::nlohmann_json box2d::box2d yaml-cpp)
    target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/tests)
    target_compile_definitions(${name} PRIVATE
      HUNT_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
      HUNT_EXE="$<TARGET_FILE:hunt>" ${HUNT_TEST_PLUGIN_DEFS})
    add_dependencies(${name} hunt ${HUNT_TEST_PLUGINS})
    if(HUNT_PCH)
      # Test programs share one precompiled GoogleTest + library set (test_engine, the first, builds it).
      if(TARGET test_engine AND NOT name STREQUAL "test_engine")
        target_precompile_headers(${name} REUSE_FROM test_engine)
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
  set(HUNT_SANITIZE_SHARDS_test_figures 6 25)
  set(HUNT_SANITIZE_SHARDS_test_apps_batch 4 20)
  set(HUNT_SANITIZE_SHARDS_test_apps 3 15)
  set(HUNT_SANITIZE_SHARDS_test_engine 3 10)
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
    # ... and it hands hunt batch a --jobs only when given one (a stand-in hunt, no runs).
    add_test(NAME docs_tables_options
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/docs/docs_tables_options_test.sh
                     ${CMAKE_CURRENT_SOURCE_DIR})
    # Every yaml and sh example of README.md and docs/*.md runs as written (tests/docs/), and
    # the checker itself fails on broken examples.
    add_test(NAME docs_examples COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/tests/docs/docs_examples.py
             --build ${CMAKE_CURRENT_BINARY_DIR} --jobs 2)
    add_test(NAME docs_examples_checker COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/tests/docs/docs_examples.py
             --self-test --build ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(docs_examples PROPERTIES TIMEOUT 300 COST 40)
  endif()
  # The library as an outside project uses it (tests/install/install_test.sh): installed into a
  # temporary prefix, the example and its plugin built against that prefix only, the plugin
  # loaded by the installed hunt. Release only: a sanitized build's libraries need the
  # sanitizer runtime in the outside project too.
  if(NOT HUNT_SANITIZE)
    add_test(NAME install COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/install/install_test.sh
             ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(install PROPERTIES TIMEOUT 900 COST 60)
  endif()
  # The engine library's dynamic dependencies hold nothing of rendering or YAML.
  add_test(NAME engine_is_headless COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/engine/headless_test.sh
           $<TARGET_FILE:hunt_engine> $<TARGET_FILE:hunt_gl> $<TARGET_FILE:hunt_render>)
  # The main job's set-up installs none of the test rig (scripts/setup.sh's two lists, against
  # the apt cache's dependency closure).
  add_test(NAME setup_split COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/setup/setup_split_test.sh)
  # Every decision label the sources and docs cite is defined in docs/decisions.md, and no
  # comment cites the restated specifications; the _checker run proves each rule can fail.
  add_test(NAME decision_labels COMMAND /usr/bin/python3
           ${CMAKE_CURRENT_SOURCE_DIR}/tests/docs/test_decision_labels.py --root ${CMAKE_CURRENT_SOURCE_DIR})
  add_test(NAME decision_labels_checker COMMAND /usr/bin/python3
           ${CMAKE_CURRENT_SOURCE_DIR}/tests/docs/test_decision_labels.py --self-test)
  foreach(layer engine physics strategies io output recording experiments render viewer figures apps)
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
      add_dependencies(hunt_bench hunt_gl)
      target_link_libraries(hunt_bench PRIVATE hunt_experiments hunt_render box2d::box2d benchmark::benchmark)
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
