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
option(SAFEPATH_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SAFEPATH_FUZZ     "Build the libFuzzer targets under fuzz/ (clang only; scripts/fuzz)" OFF)

set(SAFEPATH_WARNINGS -Wall -Wextra)
if(SAFEPATH_WERROR)
  list(APPEND SAFEPATH_WARNINGS -Werror)
endif()
# GCC 12's -Wmaybe-uninitialized misfires inside libstdc++'s <regex> and
# std::function under -fsanitize=address (tests/io/manifest_test.cpp failed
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
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(nanoflann REQUIRED)
find_package(benchmark REQUIRED)
find_package(Threads REQUIRED)
# OMPL 1.5.2's config defines variables only, no imported target; its
# OMPL_LIBRARIES names the Boost .so files of the -dev packages.
find_package(ompl REQUIRED)
find_path(LBFGSPP_INCLUDE_DIR LBFGSB.h REQUIRED)
# Dense linear algebra (the GP's Cholesky, inverse and large products) on
# OpenBLAS, which carries LAPACK and picks its kernels for the CPU at run time
# (lib/gp/lapack.cpp calls its Fortran interface directly, so one OpenBLAS
# with one thread pool serves both BLAS and LAPACK calls).
find_library(SAFEPATH_OPENBLAS NAMES openblas REQUIRED)

# The library -----------------------------------------------------------------
# One target; each concept folder under lib/ contributes its .cpp files, so a
# new kernel or planner is a new file and nothing else in the build changes.
file(GLOB_RECURSE SAFEPATH_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/lib/*.cpp)
add_library(safepath STATIC ${SAFEPATH_SOURCES})
# Headers are included as "safepath/<concept>/<file>.hpp", so they cannot clash
# with a user's own. In the build tree include/safepath is a link to lib/; an
# installed tree has the headers themselves under include/safepath.
set(SAFEPATH_BUILD_INCLUDE ${PROJECT_BINARY_DIR}/include)
file(MAKE_DIRECTORY ${SAFEPATH_BUILD_INCLUDE})
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/lib ${SAFEPATH_BUILD_INCLUDE}/safepath SYMBOLIC)
target_include_directories(safepath PUBLIC $<BUILD_INTERFACE:${SAFEPATH_BUILD_INCLUDE}>)
target_include_directories(safepath SYSTEM PUBLIC ${LBFGSPP_INCLUDE_DIR})
target_include_directories(safepath SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
target_link_libraries(safepath
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json nanoflann::nanoflann Threads::Threads ${SAFEPATH_OPENBLAS}
  PRIVATE ${OMPL_LIBRARIES})
target_compile_options(safepath PRIVATE ${SAFEPATH_WARNINGS})
target_compile_definitions(safepath PUBLIC SAFEPATH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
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
file(GLOB SAFEPATH_DRIVERS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/bench/*.cpp)
foreach(src ${SAFEPATH_DRIVERS})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  list(APPEND SAFEPATH_DRIVER_TARGETS ${name})
  target_link_libraries(${name} PRIVATE safepath CLI11::CLI11)
  target_compile_options(${name} PRIVATE ${SAFEPATH_WARNINGS})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
endforeach()

# Google Benchmark suite: every bench/timing/*.cpp goes into bench/timing ------
file(GLOB SAFEPATH_TIMING CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/bench/timing/*.cpp)
if(SAFEPATH_TIMING)
  add_executable(timing ${SAFEPATH_TIMING})
  target_link_libraries(timing PRIVATE safepath benchmark::benchmark benchmark::benchmark_main)
  target_include_directories(timing SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
  target_link_libraries(timing PRIVATE ${OMPL_LIBRARIES})
  target_compile_options(timing PRIVATE ${SAFEPATH_WARNINGS})
  set_target_properties(timing PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
endif()

# Tests -------------------------------------------------------------------------
if(SAFEPATH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# Fuzz targets (a separate clang build dir: scripts/fuzz) ----------------------
if(SAFEPATH_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "SAFEPATH_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_subdirectory(fuzz)
endif()
