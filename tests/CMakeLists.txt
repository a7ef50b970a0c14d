find_package(GTest QUIET)
kerf_require("GoogleTest" "libgtest-dev" GTest_FOUND)
file(GLOB KERF_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
# test_main.cpp holds main(): MPI/Kokkos are started lazily by the tests that need them
# (kerf_test::ensure_mpi), so the binary links GTest::gtest, not GTest::gtest_main.
add_executable(kerf_unit_tests ${CMAKE_CURRENT_SOURCE_DIR}/test_main.cpp ${KERF_UNIT_TESTS})
target_link_libraries(kerf_unit_tests PRIVATE kerf_lib kerf_diff_lib GTest::gtest)  # kerf_diff_lib: its Exodus reader
target_include_directories(kerf_unit_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# End-to-end tests run the kerf executable and read files of the source tree.
target_compile_definitions(kerf_unit_tests PRIVATE KERF_EXE="$<TARGET_FILE:kerf>"
                                                   KERF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(kerf_unit_tests kerf)
include(GoogleTest)
gtest_discover_tests(kerf_unit_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

# docs/parameters.md is generated from the components' specs; it must match the code.
add_test(NAME docs.parameters_up_to_date
         COMMAND bash -c "diff -u '${CMAKE_SOURCE_DIR}/docs/parameters.md' <('$<TARGET_FILE:kerf>' --parameters-markdown) || { echo 'docs/parameters.md is stale: regenerate it with: build/kerf --parameters-markdown > docs/parameters.md'; exit 1; }")
set_tests_properties(docs.parameters_up_to_date PROPERTIES LABELS unit)
