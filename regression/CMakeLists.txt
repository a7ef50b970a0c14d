# The comparator and the regression cases.
add_subdirectory(kerf_diff)

if(NOT KERF_BUILD_TESTS)
  return()
endif()

# Every case folder under peridigm/ (Peridigm's own cases, decks unmodified) and kerf/ (Kerf's
# cases) is found by convention: each gold file NAME_gold.e is compared with the output NAME.e of
# the deck NAME.xml / NAME.yaml (or the folder's only deck), using NAME.comp (or the folder's only
# .comp). A file `ranks` in the folder lists the rank counts to run (default: 1 2).
find_program(KERF_MPIEXEC NAMES mpiexec mpirun REQUIRED)
file(GLOB KERF_CASE_DIRS LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/peridigm/* ${CMAKE_CURRENT_SOURCE_DIR}/kerf/*)
foreach(dir ${KERF_CASE_DIRS})
  if(NOT IS_DIRECTORY ${dir})
    continue()
  endif()
  get_filename_component(case ${dir} NAME)
  get_filename_component(suite ${dir} DIRECTORY)
  get_filename_component(suite ${suite} NAME)
  set(ranks 1 2)
  if(EXISTS ${dir}/ranks)
    file(STRINGS ${dir}/ranks ranks)
    string(REPLACE " " ";" ranks "${ranks}")
  endif()
  file(GLOB golds ${dir}/*_gold.e)
  file(GLOB decks ${dir}/*.xml ${dir}/*.yaml)
  file(GLOB comps ${dir}/*.comp)
  foreach(gold ${golds})
    get_filename_component(name ${gold} NAME)
    string(REGEX REPLACE "_gold\\.e$" "" name ${name})
    set(deck "")
    foreach(ext xml yaml)
      if(EXISTS ${dir}/${name}.${ext})
        set(deck ${dir}/${name}.${ext})
      endif()
    endforeach()
    if(NOT deck)
      list(LENGTH decks n)
      if(n EQUAL 1)
        set(deck ${decks})
      else()
        message(FATAL_ERROR "regression case ${dir}: no deck for ${name}_gold.e")
      endif()
    endif()
    set(comp ${dir}/${name}.comp)
    if(NOT EXISTS ${comp})
      set(comp ${comps})
    endif()
    foreach(np ${ranks})
      set(test regression.${suite}.${name}.np${np})
      add_test(NAME ${test}
               COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_case.sh $<TARGET_FILE:kerf> $<TARGET_FILE:kerf-diff>
                       ${KERF_MPIEXEC} ${np} ${CMAKE_CURRENT_BINARY_DIR}/runs/${suite}/${name}/np${np}
                       ${deck} ${name}.e ${gold} ${comp})
      set_tests_properties(${test} PROPERTIES LABELS "regression" PROCESSORS ${np} TIMEOUT 600)
    endforeach()
  endforeach()
endforeach()

# Parallel consistency: each deck in consistency/ run serially and with 2 and 3 ranks must agree
# to round-off (consistency/consistency.comp).
file(GLOB KERF_CONSISTENCY_DECKS ${CMAKE_CURRENT_SOURCE_DIR}/consistency/*.yaml ${CMAKE_CURRENT_SOURCE_DIR}/consistency/*.xml)
foreach(deck ${KERF_CONSISTENCY_DECKS})
  get_filename_component(name ${deck} NAME_WE)
  foreach(np 2 3)
    set(test regression.consistency.${name}.np${np})
    add_test(NAME ${test}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_consistency.sh $<TARGET_FILE:kerf> $<TARGET_FILE:kerf-diff>
                     ${KERF_MPIEXEC} ${np} ${CMAKE_CURRENT_BINARY_DIR}/runs/consistency/${name}/np${np} ${deck}
                     ${name}.e ${CMAKE_CURRENT_SOURCE_DIR}/consistency/consistency.comp)
    set_tests_properties(${test} PROPERTIES LABELS "regression" PROCESSORS ${np} TIMEOUT 600)
  endforeach()
endforeach()
