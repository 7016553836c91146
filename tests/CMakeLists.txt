find_package(GTest REQUIRED)
include(GoogleTest)

# One test executable per concept folder (tests/<concept>/*.cpp mirrors lib/).
file(GLOB SAFEPATH_TEST_DIRS LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${SAFEPATH_TEST_DIRS})
  if(IS_DIRECTORY ${dir})
    get_filename_component(concept ${dir} NAME)
    file(GLOB srcs CONFIGURE_DEPENDS ${dir}/*.cpp)
    if(srcs)
      set(target test_${concept})
      add_executable(${target} ${srcs})
      target_link_libraries(${target} PRIVATE safepath GTest::gtest GTest::gtest_main)
      target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
      target_include_directories(${target} SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
      target_link_libraries(${target} PRIVATE ${OMPL_LIBRARIES})
      target_compile_options(${target} PRIVATE ${SAFEPATH_WARNINGS})
      # Tests run the command-line drivers, so building a test builds them too.
      add_dependencies(${target} ${SAFEPATH_DRIVER_TARGETS})
      # Tests that drive the command-line binaries find them here, and the
      # committed scenarios in the source tree; the GPML
      # oracle's reference values are data inside the tree (tests/data/gpml).
      target_compile_definitions(${target} PRIVATE
        SAFEPATH_BINARY_DIR="${PROJECT_BINARY_DIR}"
        SAFEPATH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
        SAFEPATH_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios"
        SAFEPATH_ORACLE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data/gpml")
      gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${concept})
    endif()
  endif()
endforeach()
