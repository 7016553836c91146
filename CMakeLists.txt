cmake_minimum_required(VERSION 3.18)
project(safepath VERSION 0.1.0 LANGUAGES CXX)

# Build settings --------------------------------------------------------------
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SAFEPATH_NATIVE   "Compile with -march=native (faster, not portable)" OFF)
option(SAFEPATH_SANITIZE "Build with -fsanitize=address,undefined" OFF)
option(SAFEPATH_WERROR   "Treat warnings in the project's own code as errors" OFF)
# As a subproject (add_subdirectory) only the library is built by default.
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(SAFEPATH_TOP_LEVEL ON)
else()
  set(SAFEPATH_TOP_LEVEL OFF)
endif()
option(SAFEPATH_BUILD_TESTS "Build the GoogleTest suite (needs libgtest-dev)" ${SAFEPATH_TOP_LEVEL})
option(SAFEPATH_BUILD_DRIVERS "Build the command-line drivers bench/* (needs libcli11-dev)" ${SAFEPATH_TOP_LEVEL})
option(SAFEPATH_BUILD_TIMING "Build the Google Benchmark suite bench/timing (needs libbenchmark-dev)" ${SAFEPATH_TOP_LEVEL})
option(SAFEPATH_FUZZ     "Build the libFuzzer targets under fuzz/ (clang only; scripts/fuzz)" OFF)

set(SAFEPATH_WARNINGS -Wall -Wextra)
if(SAFEPATH_WERROR)
  list(APPEND SAFEPATH_WARNINGS -Werror)
endif()
# GCC 12's -Wmaybe-uninitialized misfires inside libstdc++'s <regex> and
# std::function under -fsanitize=address (tests/unit/app/manifest_test.cpp failed
# the ASan -Werror build); the Release build keeps the warning.
if(SAFEPATH_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  list(APPEND SAFEPATH_WARNINGS -Wno-maybe-uninitialized)
endif()
if(SAFEPATH_NATIVE)
  add_compile_options(-march=native)
endif()
if(SAFEPATH_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Dependencies: Debian 12 packages only (scripts/install-deps) ----------------
# The library needs Eigen, nlohmann-json, nanoflann, LBFGSpp, OMPL and OpenBLAS;
# CLI11, Google Benchmark and GoogleTest only the drivers, timings and tests.
include(GNUInstallDirs)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(nanoflann REQUIRED)
find_package(Threads REQUIRED)
if(SAFEPATH_BUILD_TESTS AND NOT SAFEPATH_BUILD_DRIVERS)
  message(FATAL_ERROR "SAFEPATH_BUILD_TESTS needs SAFEPATH_BUILD_DRIVERS: the tests run the command-line drivers")
endif()
if(SAFEPATH_BUILD_DRIVERS)
  find_package(CLI11 REQUIRED)
endif()
if(SAFEPATH_BUILD_TIMING)
  find_package(benchmark REQUIRED)
endif()
# OMPL 1.5.2's config defines variables only, no imported target; its
# OMPL_LIBRARIES names the Boost .so files of the -dev packages.
find_package(ompl REQUIRED)
find_path(LBFGSPP_INCLUDE_DIR LBFGSB.h REQUIRED)
# Dense linear algebra (the GP's Cholesky, inverse and large products) on
# OpenBLAS, which carries LAPACK and picks its kernels for the CPU at run time
# (lib/safepath/gp/linalg/lapack.cpp calls its Fortran interface directly, so one OpenBLAS
# with one thread pool serves both BLAS and LAPACK calls).
find_library(SAFEPATH_OPENBLAS NAMES openblas REQUIRED)
# The real fields' .npz archives are zip files whose entries may be deflated
# (lib/safepath/io/zip_archive.cpp inflates them with zlib).
find_package(ZLIB REQUIRED)

# The library -----------------------------------------------------------------
# One target; each concept folder under lib/ contributes its .cpp files, so a
# new kernel or planner is a new file and nothing else in the build changes.
file(GLOB_RECURSE SAFEPATH_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/lib/*.cpp)
add_library(safepath STATIC ${SAFEPATH_SOURCES})
# Headers are included as "safepath/<module>/<file>.hpp", so they cannot clash
# with a user's own: lib/ is the include root and lib/safepath/ the library, in
# the source tree as in an installed one (include/safepath/).
set(SAFEPATH_BUILD_INCLUDE ${PROJECT_SOURCE_DIR}/lib)
target_include_directories(safepath PUBLIC
  $<BUILD_INTERFACE:${SAFEPATH_BUILD_INCLUDE}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(safepath SYSTEM PRIVATE ${LBFGSPP_INCLUDE_DIR} ${OMPL_INCLUDE_DIRS})
# OMPL and OpenBLAS are found as plain file paths; a static library's users
# link them too, so the installed package finds them again on the user's
# machine (cmake/safepathConfig.cmake.in) rather than carrying this one's paths.
target_link_libraries(safepath
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE nanoflann::nanoflann ZLIB::ZLIB $<BUILD_INTERFACE:${SAFEPATH_OPENBLAS}> $<BUILD_INTERFACE:${OMPL_LIBRARIES}>)
target_compile_options(safepath PRIVATE ${SAFEPATH_WARNINGS})
# The nn kernel's pair loops vectorise only if sqrt may be inlined (no errno)
# and the arcsine's selects may evaluate both sides (no trapping); neither
# changes a result, and nothing in the library reads errno or FP traps.
set_source_files_properties(${PROJECT_SOURCE_DIR}/lib/safepath/gp/kernels/nn.cpp
  PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math")
# The small-block Cholesky's two forms (one block, blocks side by side) give
# the same bits only if neither contracts a * b + c into an FMA (an option
# such as SAFEPATH_NATIVE would allow it), so contraction is off there.
set_source_files_properties(${PROJECT_SOURCE_DIR}/lib/safepath/gp/linalg/small_spd.cpp
  PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
# Unit provenance records (lib/safepath/core/unit_store.hpp) name the commit of this
# checkout, asked of git at run time (a configure-time commit would go stale).
set_source_files_properties(${PROJECT_SOURCE_DIR}/lib/safepath/core/unit_store.cpp
  PROPERTIES COMPILE_DEFINITIONS SAFEPATH_LIBRARY_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# Where load_scenario finds the ids a-f by default: the installed copy (the
# drivers built here pass the tree's scenarios/ instead; docs in scenario.hpp).
target_compile_definitions(safepath PRIVATE
  SAFEPATH_INSTALLED_SCENARIO_DIR="${CMAKE_INSTALL_FULL_DATADIR}/safepath/scenarios")
add_library(safepath::safepath ALIAS safepath)
# A sanitized static library needs the sanitizer runtimes in whatever links it,
# and its users compiled the same way: Eigen's inline allocator differs under
# ASan, so an unsanitized caller frees with the wrong one (in-tree targets get
# the flags from add_compile_options already).
if(SAFEPATH_SANITIZE)
  target_compile_options(safepath INTERFACE $<INSTALL_INTERFACE:-fsanitize=address,undefined>)
  target_link_options(safepath INTERFACE -fsanitize=address,undefined)
endif()
# What the provenance manifest reports about this build.
string(TOUPPER "${CMAKE_BUILD_TYPE}" SAFEPATH_BUILD_TYPE_UPPER)
get_directory_property(SAFEPATH_DIR_OPTIONS COMPILE_OPTIONS)
list(APPEND SAFEPATH_DIR_OPTIONS ${SAFEPATH_WARNINGS})
string(REPLACE ";" " " SAFEPATH_DIR_OPTIONS "${SAFEPATH_DIR_OPTIONS}")
target_compile_definitions(safepath PRIVATE
  SAFEPATH_BUILD_TYPE="${CMAKE_BUILD_TYPE}"
  SAFEPATH_CXX_FLAGS="${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${SAFEPATH_BUILD_TYPE_UPPER}} ${SAFEPATH_DIR_OPTIONS}"
  SAFEPATH_OMPL_VERSION="${OMPL_VERSION}")

# Command-line drivers: bench/<name>.cpp -> bench/<name> ----------------------
# Targets are safepath_<name>, so they cannot clash in a parent project; the
# programs keep their short names. They are this tree's tools, so they default
# to its scenarios/ and name its git commit in manifests.
if(SAFEPATH_BUILD_DRIVERS)
  file(GLOB SAFEPATH_DRIVERS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/bench/*.cpp)
  foreach(src ${SAFEPATH_DRIVERS})
    get_filename_component(name ${src} NAME_WE)
    add_executable(safepath_${name} ${src})
    list(APPEND SAFEPATH_DRIVER_TARGETS safepath_${name})
    target_link_libraries(safepath_${name} PRIVATE safepath CLI11::CLI11)
    target_compile_options(safepath_${name} PRIVATE ${SAFEPATH_WARNINGS})
    target_compile_definitions(safepath_${name} PRIVATE
      SAFEPATH_TREE_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios" SAFEPATH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    set_target_properties(safepath_${name} PROPERTIES OUTPUT_NAME ${name} RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
  endforeach()
endif()

# Google Benchmark suite: every bench/timing/*.cpp goes into bench/timing ------
file(GLOB SAFEPATH_TIMING CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/bench/timing/*.cpp)
if(SAFEPATH_BUILD_TIMING AND SAFEPATH_TIMING)
  add_executable(safepath_timing ${SAFEPATH_TIMING})
  target_link_libraries(safepath_timing PRIVATE safepath benchmark::benchmark benchmark::benchmark_main)
  target_include_directories(safepath_timing SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
  target_link_libraries(safepath_timing PRIVATE ${OMPL_LIBRARIES})
  target_compile_options(safepath_timing PRIVATE ${SAFEPATH_WARNINGS})
  target_compile_definitions(safepath_timing PRIVATE
    SAFEPATH_TREE_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios" SAFEPATH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set_target_properties(safepath_timing PROPERTIES OUTPUT_NAME timing RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
endif()

# What scripts/reproduce runs (the drivers of its pipeline_drivers line) and
# the timing suite, nothing else, so that `make reproduce-quick` on a new
# machine builds only these; `make build` and `make test` build the rest.
add_custom_target(safepath_pipeline)
file(STRINGS ${PROJECT_SOURCE_DIR}/scripts/reproduce SAFEPATH_PIPELINE_LINE REGEX "^pipeline_drivers=")
string(REGEX REPLACE "^pipeline_drivers=\"([^\"]*)\".*" "\\1" SAFEPATH_PIPELINE_DRIVERS "${SAFEPATH_PIPELINE_LINE}")
separate_arguments(SAFEPATH_PIPELINE_DRIVERS)
if(NOT SAFEPATH_PIPELINE_DRIVERS)
  message(FATAL_ERROR "scripts/reproduce: no line pipeline_drivers=\"...\" (the drivers make pipeline builds)")
endif()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scripts/reproduce)
if(SAFEPATH_BUILD_DRIVERS)
  foreach(name ${SAFEPATH_PIPELINE_DRIVERS})
    if(NOT TARGET safepath_${name})
      message(FATAL_ERROR "scripts/reproduce: pipeline driver '${name}' has no bench/${name}.cpp")
    endif()
    add_dependencies(safepath_pipeline safepath_${name})
  endforeach()
endif()
if(TARGET safepath_timing)
  add_dependencies(safepath_pipeline safepath_timing)
endif()

# Installed package: cmake --install <build> [--prefix P] puts libsafepath.a,
# the headers under include/safepath/<concept>/, the scenarios a-f and the
# real fields (scenarios/real/) under share/safepath/scenarios and safepathConfig.cmake (target safepath::safepath)
# in place; examples/consumer/ is a project that uses it.
include(CMakePackageConfigHelpers)
set(SAFEPATH_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/safepath)
install(TARGETS safepath EXPORT safepathTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
# The public headers only: a header with a line "// safepath: internal" is the
# library's own business and stays out (scripts/check-layers checks that no
# public header includes one, and check-install compiles each installed header).
file(GLOB_RECURSE SAFEPATH_HEADERS RELATIVE ${PROJECT_SOURCE_DIR}/lib CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/lib/safepath/*.hpp ${PROJECT_SOURCE_DIR}/lib/safepath/*.def)
foreach(header ${SAFEPATH_HEADERS})
  file(STRINGS ${PROJECT_SOURCE_DIR}/lib/${header} internal REGEX "^// safepath: internal")
  if(NOT internal)
    get_filename_component(dir ${header} DIRECTORY)
    install(FILES ${PROJECT_SOURCE_DIR}/lib/${header} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/${dir})
  endif()
endforeach()
install(DIRECTORY ${PROJECT_SOURCE_DIR}/scenarios/ DESTINATION ${CMAKE_INSTALL_DATADIR}/safepath/scenarios)
install(EXPORT safepathTargets NAMESPACE safepath:: DESTINATION ${SAFEPATH_CMAKE_DIR})
configure_package_config_file(cmake/safepathConfig.cmake.in ${PROJECT_BINARY_DIR}/safepathConfig.cmake
  INSTALL_DESTINATION ${SAFEPATH_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/safepathConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/safepathConfig.cmake ${PROJECT_BINARY_DIR}/safepathConfigVersion.cmake
  DESTINATION ${SAFEPATH_CMAKE_DIR})

# Tests -------------------------------------------------------------------------
# A machine set up for the pipeline alone (scripts/install-deps --pipeline) has
# no GoogleTest: the tests are then left out, and `make test`, which installs
# the rest, configures again and finds it (ctest fails if there are no tests).
if(SAFEPATH_BUILD_TESTS)
  find_package(GTest QUIET)
  if(NOT GTest_FOUND)
    message(STATUS "GoogleTest not found: the tests are not built (make test installs it: scripts/install-deps)")
    set(SAFEPATH_BUILD_TESTS OFF)
  endif()
endif()
if(SAFEPATH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
  # The installed package, used as another project would (examples/consumer).
  add_test(NAME InstalledPackage.ConsumerFindsLinksAndPlans
           COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-install ${PROJECT_BINARY_DIR})
  set_tests_properties(InstalledPackage.ConsumerFindsLinksAndPlans PROPERTIES LABELS install)
  # The modules' order (core < io < ... < study < app): no include goes up.
  add_test(NAME Layout.ModulesIncludeOnlyModulesBelowThem COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-layers)
  set_tests_properties(Layout.ModulesIncludeOnlyModulesBelowThem PROPERTIES LABELS "layout;unit")
endif()

# Python bindings (python/): the module `safepath`, on Debian's pybind11 ------
# On by default wherever pybind11 and Python 3's headers are found, silently off
# where not: the C++ build never needs Python. Debian's /usr/bin/python3 is
# the default interpreter (another python3 first on PATH would lack its numpy).
# Not under the sanitizers: an ASan-instrumented extension cannot be loaded
# into an uninstrumented python.
option(SAFEPATH_PYTHON "Build the Python module safepath (python/; needs pybind11-dev)" ${SAFEPATH_TOP_LEVEL})
if(SAFEPATH_PYTHON AND SAFEPATH_SANITIZE)
  message(STATUS "SAFEPATH_SANITIZE: the Python module is not built (an ASan extension cannot load into python3)")
  set(SAFEPATH_PYTHON OFF)
endif()
if(SAFEPATH_PYTHON)
  if(EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for")
  endif()
  find_package(Python3 QUIET COMPONENTS Interpreter Development.Module)
  if(Python3_FOUND)
    find_package(pybind11 2.6 CONFIG QUIET)
  endif()
  if(NOT Python3_FOUND OR NOT pybind11_FOUND)
    message(STATUS "pybind11 or Python 3's headers not found: the Python module is not built (scripts/install-deps installs them)")
    set(SAFEPATH_PYTHON OFF)
  endif()
endif()
if(SAFEPATH_PYTHON)
  # The module is a shared object that links the static library into itself.
  set_property(TARGET safepath PROPERTY POSITION_INDEPENDENT_CODE ON)
  # Its thread_locals (A*'s scratch, 160 bytes) in the initial-exec model: in a
  # module loaded by dlopen the default model calls __tls_get_addr at each
  # access, which made one A* plan 15 % slower from Python than in the drivers.
  # glibc keeps static TLS in reserve for dlopen'ed objects; executables are
  # unchanged (the linker turns initial-exec into local-exec there).
  target_compile_options(safepath PRIVATE -ftls-model=initial-exec)
  add_subdirectory(python)
endif()

# Fuzz targets (a separate clang build dir: scripts/fuzz) ----------------------
if(SAFEPATH_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "SAFEPATH_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_subdirectory(fuzz)
endif()
