find_package(GTest REQUIRED)
include(GoogleTest)

# Three tiers, each a ctest label (docs/design.md §2):
#   unit/<concept>/  one executable test_<concept> per folder, mirroring lib/safepath/;
#                    links the library only and builds no driver, so
#                    `make test-unit` is quick. A test named Slow* (a property
#                    checked at the paper's sizes) is labelled slow instead.
#   cli/, catalogue/ the drivers as a user runs them: exit codes, one-line
#                    errors, byte-identical outputs (test_cli, test_catalogue).
#   e2e/             whole pipelines and the scripts around them: crash and
#                    resume, sweep engines, the timing scripts (test_e2e).
# support/ holds what several tiers share (scratch folders, GP and plan fixtures).
add_library(safepath_test_support STATIC support/gp_test_support.cpp)
target_link_libraries(safepath_test_support PUBLIC safepath GTest::gtest)
target_include_directories(safepath_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(safepath_test_support PRIVATE ${SAFEPATH_WARNINGS})
target_compile_definitions(safepath_test_support PUBLIC
  SAFEPATH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SAFEPATH_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios"
  SAFEPATH_ORACLE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data/gpml")

function(safepath_test target srcs)
  add_executable(${target} ${srcs})
  target_link_libraries(${target} PRIVATE safepath_test_support GTest::gtest_main)
  # Some tests drive OMPL directly (the Dubins solver against OMPL's own).
  target_include_directories(${target} SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
  target_link_libraries(${target} PRIVATE ${OMPL_LIBRARIES})
  target_compile_options(${target} PRIVATE ${SAFEPATH_WARNINGS})
endfunction()

# Tests that run the command-line drivers find them in this build tree, so
# building such a test builds the drivers too; unit tests cannot name them.
function(safepath_driver_test target srcs label)
  safepath_test(${target} "${srcs}")
  add_dependencies(${target} ${SAFEPATH_DRIVER_TARGETS})
  target_compile_definitions(${target} PRIVATE SAFEPATH_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${label}")
endfunction()

file(GLOB SAFEPATH_UNIT_DIRS LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*)
foreach(dir ${SAFEPATH_UNIT_DIRS})
  get_filename_component(concept ${dir} NAME)
  file(GLOB srcs CONFIGURE_DEPENDS ${dir}/*.cpp)
  if(IS_DIRECTORY ${dir} AND srcs)
    safepath_test(test_${concept} "${srcs}")
    gtest_discover_tests(test_${concept} DISCOVERY_TIMEOUT 60 TEST_FILTER "-*.Slow*"
                         PROPERTIES LABELS "unit;${concept}")
    gtest_discover_tests(test_${concept} DISCOVERY_TIMEOUT 60 TEST_FILTER "*.Slow*"
                         PROPERTIES LABELS "slow;${concept}")
  endif()
endforeach()

file(GLOB SAFEPATH_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
safepath_driver_test(test_cli "${SAFEPATH_CLI_SOURCES}" cli)
safepath_driver_test(test_catalogue "${CMAKE_CURRENT_SOURCE_DIR}/catalogue/bad_input_catalogue_test.cpp" "cli;catalogue")
file(GLOB SAFEPATH_E2E_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/e2e/*.cpp)
safepath_driver_test(test_e2e "${SAFEPATH_E2E_SOURCES}" e2e)

# `make test-unit` builds this target (the unit tests and the library, no driver).
add_custom_target(safepath_unit_tests)
foreach(dir ${SAFEPATH_UNIT_DIRS})
  get_filename_component(concept ${dir} NAME)
  if(TARGET test_${concept})
    add_dependencies(safepath_unit_tests test_${concept})
  endif()
endforeach()
