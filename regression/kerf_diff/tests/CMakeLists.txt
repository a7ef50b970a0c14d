# kerf-diff's unit tests: small Exodus files written by the tests themselves, Peridigm's .comp
# and gold files where KERF_PERIDIGM_CASES_DIR has them (those tests skip otherwise).
add_executable(kerf_diff_tests
  cli_test.cpp
  comp_file_test.cpp
  compare_test.cpp
  test_files.cpp
  tolerance_test.cpp)
target_link_libraries(kerf_diff_tests PRIVATE kerf_diff_lib GTest::gtest GTest::gtest_main)
target_compile_options(kerf_diff_tests PRIVATE -Wall -Wextra)
target_compile_definitions(kerf_diff_tests PRIVATE
  KERF_PERIDIGM_CASES_DIR="${KERF_PERIDIGM_CASES_DIR}")

include(GoogleTest)
gtest_discover_tests(kerf_diff_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

# The executable itself on Peridigm's gold files, each against itself, as the cases will run it.
foreach(case verification/Compression_2x1x1/Compression_2x1x1 regression/WaveInBar/WaveInBar)
  set(gold "${KERF_PERIDIGM_CASES_DIR}/${case}_gold.e")
  if(EXISTS "${gold}")
    get_filename_component(name "${case}" NAME)
    add_test(NAME kerf_diff.gold_matches_itself.${name}
             COMMAND kerf-diff -stat -f "${KERF_PERIDIGM_CASES_DIR}/${case}.comp"
                     "${gold}" "${gold}")
    set_tests_properties(kerf_diff.gold_matches_itself.${name} PROPERTIES LABELS unit)
  endif()
endforeach()
