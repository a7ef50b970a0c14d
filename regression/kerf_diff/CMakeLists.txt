# kerf-diff: the Exodus II comparator the regression cases use (exodiff's job, exodiff's .comp files).
# Built inside Kerf (Kerf::ExodusII from cmake/FindExodusII.cmake) or on its own from a project
# that puts cmake/ on CMAKE_MODULE_PATH and adds this folder.
if(NOT TARGET Kerf::ExodusII)
  find_package(ExodusII REQUIRED)
endif()

add_library(kerf_diff_lib STATIC
  cli.cpp
  comp_file.cpp
  compare.cpp
  exodus_reader.cpp
  report.cpp
  tolerance.cpp)
target_include_directories(kerf_diff_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(kerf_diff_lib PUBLIC Kerf::ExodusII)
target_compile_features(kerf_diff_lib PUBLIC cxx_std_17)
target_compile_options(kerf_diff_lib PRIVATE -Wall -Wextra)

add_executable(kerf-diff main.cpp)
target_link_libraries(kerf-diff PRIVATE kerf_diff_lib)
target_compile_options(kerf-diff PRIVATE -Wall -Wextra)

# Peridigm's cases (gold files and .comp files), used by the tests when present.
set(KERF_PERIDIGM_CASES_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../../../shared/peridigm-cases"
    CACHE PATH "Folder of Peridigm's regression and verification cases")

if(NOT DEFINED KERF_BUILD_TESTS OR KERF_BUILD_TESTS)
  find_package(GTest QUIET)
  if(TARGET GTest::gtest OR GTest_FOUND)
    add_subdirectory(tests)
  endif()
endif()
