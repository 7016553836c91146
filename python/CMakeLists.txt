# The Python module safepath: a package folder (python/safepath/: __init__.py,
# the pure-Python part) beside the compiled extension safepath._safepath, laid
# out in <build>/python/ exactly as installed, so PYTHONPATH=<build>/python
# imports the built tree.
file(GLOB SAFEPATH_PY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# NO_EXTRAS: no link-time optimisation (the library it links is compiled without
# it, and its serial LTRANS step only warns and slows the link).
pybind11_add_module(safepath_python MODULE NO_EXTRAS ${SAFEPATH_PY_SOURCES})
target_link_libraries(safepath_python PRIVATE safepath)
# The static library's symbols stay inside the module (not exported): they
# bind locally, as in the drivers, and cannot clash with another extension
# that carries its own copy of the same code.
target_link_options(safepath_python PRIVATE -Wl,--exclude-libs,ALL)
target_compile_options(safepath_python PRIVATE ${SAFEPATH_WARNINGS})
target_compile_definitions(safepath_python PRIVATE
  SAFEPATH_TREE_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")
set(SAFEPATH_PY_PACKAGE ${CMAKE_CURRENT_BINARY_DIR}/safepath)
set_target_properties(safepath_python PROPERTIES OUTPUT_NAME _safepath LIBRARY_OUTPUT_DIRECTORY ${SAFEPATH_PY_PACKAGE})
file(GLOB SAFEPATH_PY_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/safepath/*.py)
foreach(f ${SAFEPATH_PY_FILES})
  get_filename_component(name ${f} NAME)
  configure_file(${f} ${SAFEPATH_PY_PACKAGE}/${name} COPYONLY)
endforeach()

# Installed beside the library: <prefix>/lib/python3/dist-packages/safepath,
# a folder Debian's python3 searches for the /usr and /usr/local prefixes.
set(SAFEPATH_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE STRING
    "Where cmake --install puts the Python package, relative to the prefix")
install(TARGETS safepath_python LIBRARY DESTINATION ${SAFEPATH_PYTHON_INSTALL_DIR}/safepath)
install(FILES ${SAFEPATH_PY_FILES} DESTINATION ${SAFEPATH_PYTHON_INSTALL_DIR}/safepath)

# pytest (python3-pytest) through ctest, label python: make test runs it. The
# tests run the drivers of this build to compare bits, so they depend on them.
if(SAFEPATH_BUILD_TESTS)
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pytest, numpy" RESULT_VARIABLE SAFEPATH_NO_PYTEST
                  OUTPUT_QUIET ERROR_QUIET)
  if(SAFEPATH_NO_PYTEST)
    message(STATUS "pytest or numpy not found for ${Python3_EXECUTABLE}: the Python tests are not run (scripts/install-deps)")
  else()
    # One ctest test per file (python.test_fields, ...), so ctest -j runs them
    # side by side and names the file that failed.
    file(GLOB SAFEPATH_PY_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
    foreach(t ${SAFEPATH_PY_TESTS})
      get_filename_component(stem ${t} NAME_WE)
      add_test(NAME python.${stem} COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${t})
      set_tests_properties(python.${stem} PROPERTIES LABELS python TIMEOUT 300
        ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};SAFEPATH_BUILD_DIR=${PROJECT_BINARY_DIR};SAFEPATH_SCENARIO_DIR=${PROJECT_SOURCE_DIR}/scenarios;PYTHONDONTWRITEBYTECODE=1")
    endforeach()
  endif()
endif()
