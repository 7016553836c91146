# libFuzzer targets for the readers of user-supplied files (clang only; a
# separate build dir: scripts/fuzz). They link a small library of just the
# reader sources, compiled with the fuzzer's coverage hooks and ASan + UBSan,
# so a fuzz build does not recompile the GP and planners.
set(SAFEPATH_FUZZ_FLAGS -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer -g)
add_library(safepath_readers STATIC
  ${PROJECT_SOURCE_DIR}/lib/safepath/field/field.cpp
  ${PROJECT_SOURCE_DIR}/lib/safepath/field/esri_ascii.cpp
  ${PROJECT_SOURCE_DIR}/lib/safepath/core/atomic_file.cpp
  ${PROJECT_SOURCE_DIR}/lib/safepath/io/csv.cpp
  ${PROJECT_SOURCE_DIR}/lib/safepath/io/npz.cpp
  ${PROJECT_SOURCE_DIR}/lib/safepath/io/zip_archive.cpp
  ${PROJECT_SOURCE_DIR}/lib/safepath/scenario/scenario.cpp
  ${PROJECT_SOURCE_DIR}/lib/safepath/scenario/generator.cpp
  ${PROJECT_SOURCE_DIR}/lib/safepath/scenario/noise.cpp
  ${PROJECT_SOURCE_DIR}/lib/safepath/plan/path_csv.cpp)
target_include_directories(safepath_readers PUBLIC ${SAFEPATH_BUILD_INCLUDE})
target_link_libraries(safepath_readers PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json ZLIB::ZLIB)
target_compile_definitions(safepath_readers PRIVATE SAFEPATH_INSTALLED_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")
target_compile_options(safepath_readers PRIVATE ${SAFEPATH_FUZZ_FLAGS} ${SAFEPATH_WARNINGS})

foreach(name asc scenario_json csv path_csv npz)
  add_executable(fuzz_${name} ${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE safepath_readers)
  target_compile_options(fuzz_${name} PRIVATE ${SAFEPATH_FUZZ_FLAGS} ${SAFEPATH_WARNINGS})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
