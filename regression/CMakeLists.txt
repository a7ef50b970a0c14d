# The comparator and the regression cases.
add_subdirectory(kerf_diff)
