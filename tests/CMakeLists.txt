find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
include(GoogleTest)

# Real recorded data lives beside the repository (../shared/data); tests that
# need it skip with a message when it is absent. ATTENDANT_DATA_DIR overrides.
set(ATTENDANT_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data" CACHE PATH "Shared real data")

add_library(attendant_test_support STATIC support/test_paths.cpp support/run_command.cpp)
target_link_libraries(attendant_test_support PUBLIC attendant_compile_options GTest::gtest)
target_compile_definitions(attendant_test_support PRIVATE
  ATTENDANT_DATA_DIR="${ATTENDANT_DATA_DIR}"
  ATTENDANT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  ATTENDANT_BINARY_DIR="${PROJECT_BINARY_DIR}")

# attendant_test(NAME SOURCES ... DEPENDS ... [LABELS ...]): one gtest
# executable; each test case becomes a ctest test with the given labels.
# Labels: "backend" tests also run in the sanitizer pass, except those also
# labelled "evaluation" (whole real data sets and scenarios: Release only).
function(attendant_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPENDS} attendant_test_support GTest::gtest_main
                                        GTest::gmock)
  gtest_discover_tests(${name} PROPERTIES LABELS "${ARG_LABELS}" DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(backend)
if(ATTENDANT_BUILD_GUI)
  add_subdirectory(widgets)
  add_subdirectory(gui)
endif()
if(ATTENDANT_BUILD_BENCH)
  add_subdirectory(bench)
endif()
