# The comparator and the regression cases.
add_subdirectory(kerf_diff)

if(NOT KERF_BUILD_TESTS)
  return()
endif()

# kerf-check: Kerf's own cases checked against analytic solutions and conservation laws.
add_executable(kerf-check kerf/checks/kerf_check.cpp)
target_link_libraries(kerf-check PRIVATE kerf_diff_lib)
add_executable(make-hex-mesh kerf/checks/make_hex_mesh.cpp)
target_link_libraries(make-hex-mesh PRIVATE Kerf::ExodusII)

# Every case folder under peridigm/ (Peridigm's own cases, decks unmodified) and kerf/ (Kerf's
# cases) is found by convention: each gold file NAME_gold.e is compared with the output NAME.e of
# the deck NAME.xml / NAME.yaml (or the folder's only deck), using NAME.comp (or the folder's only
# .comp). A file `ranks` in the folder lists the rank counts to run (default: 1 2).
find_program(KERF_MPIEXEC NAMES mpiexec mpirun REQUIRED)
file(GLOB KERF_CASE_DIRS LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/peridigm/* ${CMAKE_CURRENT_SOURCE_DIR}/kerf/*)
foreach(dir ${KERF_CASE_DIRS})
  if(NOT IS_DIRECTORY ${dir} OR dir MATCHES "/kerf/checks$")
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
  if(EXISTS ${dir}/check)
    file(GLOB deck ${dir}/*.yaml ${dir}/*.xml)
    get_filename_component(name ${deck} NAME_WE)
    add_test(NAME regression.${suite}.${case}.physics
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/kerf/run_checks.sh $<TARGET_FILE:kerf> $<TARGET_FILE:kerf-check>
                     ${CMAKE_CURRENT_BINARY_DIR}/runs/${suite}/${case}/physics ${deck} ${name}.e ${dir}/check)
    set_tests_properties(regression.${suite}.${case}.physics PROPERTIES LABELS "regression" TIMEOUT 600)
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
    # A folder with one gold file names its tests (Peridigm's two Bar_*_QS cases both write
    # Bar.e); a folder with several names each by its gold file.
    set(label ${name})
    list(LENGTH golds ngolds)
    if(ngolds EQUAL 1)
      set(label ${case})
    endif()
    foreach(np ${ranks})
      set(test regression.${suite}.${label}.np${np})
      add_test(NAME ${test}
               COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_case.sh $<TARGET_FILE:kerf> $<TARGET_FILE:kerf-diff>
                       ${KERF_MPIEXEC} ${np} ${CMAKE_CURRENT_BINARY_DIR}/runs/${suite}/${label}/np${np}
                       ${deck} ${name}.e ${gold} ${comp})
      set_tests_properties(${test} PROPERTIES LABELS "regression" PROCESSORS ${np} TIMEOUT 600)
    endforeach()
  endforeach()
endforeach()

# Parallel consistency: each deck in consistency/ run serially and with 2 and 3 ranks must agree
# to round-off (consistency/consistency.comp, or the deck's own NAME.comp).
file(GLOB KERF_CONSISTENCY_DECKS ${CMAKE_CURRENT_SOURCE_DIR}/consistency/*.yaml ${CMAKE_CURRENT_SOURCE_DIR}/consistency/*.xml)
foreach(deck ${KERF_CONSISTENCY_DECKS})
  get_filename_component(name ${deck} NAME_WE)
  # A deck's own NAME.comp, when it has one, replaces consistency.comp.
  set(comp ${CMAKE_CURRENT_SOURCE_DIR}/consistency/consistency.comp)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/consistency/${name}.comp)
    set(comp ${CMAKE_CURRENT_SOURCE_DIR}/consistency/${name}.comp)
  endif()
  foreach(np 2 3)
    set(test regression.consistency.${name}.np${np})
    add_test(NAME ${test}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_consistency.sh $<TARGET_FILE:kerf> $<TARGET_FILE:kerf-diff>
                     ${KERF_MPIEXEC} ${np} ${CMAKE_CURRENT_BINARY_DIR}/runs/consistency/${name}/np${np} ${deck}
                     ${name}.e ${comp})
    set_tests_properties(${test} PROPERTIES LABELS "regression" PROCESSORS ${np} TIMEOUT 600)
  endforeach()
endforeach()

# ParaView opens Kerf's files: the default scene (element and global variables) and a parallel
# run, checked with pvbatch under xvfb-run (Debian's paraview, python3-paraview, xvfb; scripts/test.sh installs
# them). Skipped with a message when they are absent.
find_program(KERF_PVBATCH pvbatch)
find_program(KERF_XVFB_RUN xvfb-run)
if(KERF_PVBATCH AND KERF_XVFB_RUN)
  set(pv ${CMAKE_CURRENT_SOURCE_DIR}/paraview/run_check.sh)
  add_test(NAME paraview.default_scene
           COMMAND bash ${pv} $<TARGET_FILE:kerf> ${KERF_MPIEXEC} 1 ${CMAKE_CURRENT_BINARY_DIR}/runs/paraview/default
                   ${CMAKE_SOURCE_DIR}/input_decks/expanding_ring/expanding_ring.yaml expanding_ring.e 6120 12
                   Displacement,Velocity Damage,Dilatation,Number_Of_Neighbors,Element_Id,Proc_Num
                   Global_Kinetic_Energy,Global_Strain_Energy)
  add_test(NAME paraview.parallel_run
           COMMAND bash ${pv} $<TARGET_FILE:kerf> ${KERF_MPIEXEC} 2 ${CMAKE_CURRENT_BINARY_DIR}/runs/paraview/parallel
                   ${CMAKE_CURRENT_SOURCE_DIR}/peridigm/WaveInBar/WaveInBar.xml WaveInBar.e 525 12
                   Displacement,Velocity,Force_Density Element_Id,Proc_Num,Dilatation,Weighted_Volume,Damage,Number_Of_Neighbors -)
  add_test(NAME paraview.after_kill_9
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/paraview/run_kill_check.sh $<TARGET_FILE:kerf>
                   ${CMAKE_CURRENT_BINARY_DIR}/runs/paraview/after_kill_9 ${CMAKE_CURRENT_SOURCE_DIR}/long_ring.yaml
                   expanding_ring.e 6120 Displacement,Velocity Damage,Dilatation,Number_Of_Neighbors)
  set_tests_properties(paraview.default_scene paraview.parallel_run paraview.after_kill_9 PROPERTIES LABELS "regression;paraview" TIMEOUT 600)
  set_tests_properties(paraview.parallel_run PROPERTIES PROCESSORS 2)
else()
  message(STATUS "ParaView checks skipped: pvbatch or xvfb-run not found (scripts/test.sh installs paraview, python3-paraview and xvfb)")
endif()

# Discretization equivalence: the decks of each group in equivalence/ describe the same body in
# different ways (generated grid, text file, Exodus mesh) and must give the same answer.
file(GLOB KERF_EQUIVALENCE_GROUPS LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/equivalence/*)
foreach(dir ${KERF_EQUIVALENCE_GROUPS})
  if(NOT IS_DIRECTORY ${dir})
    continue()
  endif()
  get_filename_component(group ${dir} NAME)
  file(GLOB decks ${dir}/*.yaml ${dir}/*.xml)
  list(SORT decks)
  set(comp ${CMAKE_CURRENT_SOURCE_DIR}/equivalence/equivalence.comp)
  if(EXISTS ${dir}/equivalence.comp)
    set(comp ${dir}/equivalence.comp)
  endif()
  add_test(NAME regression.equivalence.${group}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/equivalence/run_equivalence.sh $<TARGET_FILE:kerf> $<TARGET_FILE:kerf-diff>
                   ${CMAKE_CURRENT_BINARY_DIR}/runs/equivalence/${group} ${comp} ${decks})
  set_tests_properties(regression.equivalence.${group} PROPERTIES LABELS "regression" TIMEOUT 600)
endforeach()

# The comparator against a second, independent reading of the same files (ncdump, from Debian's
# netcdf-bin) on three cases, one of them written by 2 ranks.
find_program(KERF_NCDUMP ncdump)
find_package(Python3 COMPONENTS Interpreter QUIET)
if(KERF_NCDUMP AND Python3_FOUND)
  set(P ${CMAKE_CURRENT_SOURCE_DIR}/peridigm)
  foreach(spec
      "WaveInBar|2|WaveInBar/WaveInBar.xml|WaveInBar/WaveInBar|DisplacementX;VelocityY;Force_DensityZ;Dilatation;Weighted_Volume"
      "BondBreakingInitialVelocity|1|BondBreakingInitialVelocity/BondBreakingInitialVelocity.xml|BondBreakingInitialVelocity/BondBreakingInitialVelocity|DisplacementY;VelocityY;Damage;Dilatation"
      "Body_Force_Explicit|1|Body_Force/Body_Force_Explicit.xml|Body_Force/Body_Force_Explicit|DisplacementZ;VelocityX;VelocityZ")
    string(REPLACE "|" ";" parts "${spec}")
    list(GET parts 0 name)
    list(GET parts 1 np)
    list(GET parts 2 deck)
    list(GET parts 3 gold)
    list(SUBLIST parts 4 -1 vars)
    add_test(NAME regression.comparator_independent.${name}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/kerf_diff/run_independent.sh $<TARGET_FILE:kerf> $<TARGET_FILE:kerf-diff>
                     ${KERF_MPIEXEC} ${np} ${CMAKE_CURRENT_BINARY_DIR}/runs/independent/${name} ${P}/${deck} ${name}.e
                     ${P}/${gold}_gold.e ${vars})
    set_tests_properties(regression.comparator_independent.${name} PROPERTIES LABELS "regression" PROCESSORS ${np})
  endforeach()
else()
  message(STATUS "Independent comparator check skipped: ncdump (netcdf-bin) or python3 not found")
endif()

# Clean interruption: SIGINT finishes and writes the current step, exit code 4.
add_test(NAME regression.interrupt
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_interrupt.sh $<TARGET_FILE:kerf> $<TARGET_FILE:kerf-diff>
                 ${CMAKE_CURRENT_BINARY_DIR}/runs/interrupt ${CMAKE_CURRENT_SOURCE_DIR}/long_ring.yaml expanding_ring.e)
set_tests_properties(regression.interrupt PROPERTIES LABELS "regression" TIMEOUT 120)
add_test(NAME regression.interrupt_quasi_static
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_interrupt.sh $<TARGET_FILE:kerf> $<TARGET_FILE:kerf-diff>
                 ${CMAKE_CURRENT_BINARY_DIR}/runs/interrupt_quasi_static ${CMAKE_CURRENT_SOURCE_DIR}/long_bar_qs.xml long_bar_qs.e)
set_tests_properties(regression.interrupt_quasi_static PROPERTIES LABELS "regression" TIMEOUT 120)

# Checkpoint/restart: runs stopped (shortened deck, SIGINT, kill -9, corrupted checkpoints) and
# resumed equal uninterrupted runs, bit for bit on the same rank count (restart/run_restart.sh).
foreach(scenario split interrupt terminate kill_loop ranks corrupt refuse minutes contact implicit rerun)
  set(test regression.restart.${scenario})
  add_test(NAME ${test}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/restart/run_restart.sh ${scenario} $<TARGET_FILE:kerf>
                   $<TARGET_FILE:kerf-diff> ${KERF_MPIEXEC} ${CMAKE_CURRENT_BINARY_DIR}/runs/restart/${scenario})
  set_tests_properties(${test} PROPERTIES LABELS "regression;restart" TIMEOUT 600)
endforeach()
set_tests_properties(regression.restart.ranks PROPERTIES PROCESSORS 3)
set_tests_properties(regression.restart.contact PROPERTIES PROCESSORS 2)

# Contact holds: two cubes closing at up to 250 m/s never pass through each other (faster speeds
# are reported, not asserted).
add_test(NAME regression.contact.no_pass_through
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/contact/run_impact.sh $<TARGET_FILE:kerf> $<TARGET_FILE:kerf-check>
                 ${CMAKE_CURRENT_BINARY_DIR}/runs/contact/no_pass_through)
set_tests_properties(regression.contact.no_pass_through PROPERTIES LABELS "regression;contact" TIMEOUT 600)

# Correspondence zero-energy modes: a noisy free block's non-uniform deformation grows without
# stabilization and stays bounded (and 100x smaller) with Wu Ren or Nonuniform Elastic.
add_test(NAME regression.correspondence.zero_energy_modes
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/correspondence/run_zero_energy.sh $<TARGET_FILE:kerf>
                 ${CMAKE_CURRENT_BINARY_DIR}/runs/correspondence/zero_energy_modes)
set_tests_properties(regression.correspondence.zero_energy_modes PROPERTIES LABELS "regression;correspondence" TIMEOUT 600)

# Correspondence local gradient at essential boundaries: a clamped column's layer-mean stress
# matches F / A at least twice as well near the ends with it.
add_test(NAME regression.correspondence.local_gradient
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/correspondence/run_local_gradient.sh $<TARGET_FILE:kerf>
                 ${CMAKE_CURRENT_BINARY_DIR}/runs/correspondence/local_gradient)
set_tests_properties(regression.correspondence.local_gradient PROPERTIES LABELS "regression;correspondence" TIMEOUT 600)

# Multigrid on the matrix-free tangent (issue 4): CG iterations per Newton iteration bounded as
# the cube grows from 1,000 to 4,096 points (MueLu on the bond springs: N^0.05; Jacobi: N^0.33).
add_test(NAME regression.quasi_static.multigrid_iterations_bounded
         COMMAND bash -c "py=python3; [ -x /usr/bin/python3 ] && py=/usr/bin/python3; KERF='$<TARGET_FILE:kerf>' \"$py\" '${CMAKE_SOURCE_DIR}/bench/qs_bench.py' --growth 10 16 --steps 1 --preconditioner MueLu --max-iteration-slope 0.15")
set_tests_properties(regression.quasi_static.multigrid_iterations_bounded PROPERTIES LABELS "regression" TIMEOUT 300)

# Taylor bar (issue 6), coarse variant: 42CrMo4 Johnson-Cook bar at 287 m/s on a rigid wall,
# final length within 3% and face diameter within 10% of the reference FEM, and stable (the fine
# variant, within 2% and 5%, is a benchmark: input_decks/taylor_bar/README.md).
add_test(NAME regression.taylor_bar.coarse
         COMMAND bash -c "py=python3; [ -x /usr/bin/python3 ] && py=/usr/bin/python3; \"$py\" '${CMAKE_SOURCE_DIR}/input_decks/taylor_bar/taylor_bar.py' --variant coarse --run --check 0.03 0.10 --kerf '$<TARGET_FILE:kerf>' --out '${CMAKE_CURRENT_BINARY_DIR}/runs/taylor_bar/coarse'")
set_tests_properties(regression.taylor_bar.coarse PROPERTIES LABELS "regression;correspondence" TIMEOUT 600)

# Orthogonal cutting (issue 6), coarse variant: the reference Johnson-Cook flow and failure
# constants with the fracture-energy damage evolution (G_f from K_IC, an assumption stated in
# input_decks/orthogonal_cutting/README.md): the whole cut runs (no blow-up), the force history is
# finite and the steady cutting force is within 20% of the measurement (coarse: +2.7%).
add_test(NAME regression.orthogonal_cutting.coarse
         COMMAND bash -c "py=python3; [ -x /usr/bin/python3 ] && py=/usr/bin/python3; \"$py\" '${CMAKE_SOURCE_DIR}/input_decks/orthogonal_cutting/cutting.py' --variant coarse --h 0.10 --run --check 0.2 --kerf '$<TARGET_FILE:kerf>' --out '${CMAKE_CURRENT_BINARY_DIR}/runs/orthogonal_cutting/coarse'")
set_tests_properties(regression.orthogonal_cutting.coarse PROPERTIES LABELS "regression;correspondence" TIMEOUT 900)

# The steel workpiece (AISI 4340, REFERENCE.md's Johnson-Cook constants), coarse: no measured force,
# so the check is the chip's form: continuous (the chip's plastic-strain 90th percentile under 3x
# its median; 1.6 here, 1.7 at dx = h/16 where the Ti6Al4V chip segments at 7.7), the whole cut
# run and a finite force history.
add_test(NAME regression.orthogonal_cutting.coarse_steel
         COMMAND bash -c "py=python3; [ -x /usr/bin/python3 ] && py=/usr/bin/python3; \"$py\" '${CMAKE_SOURCE_DIR}/input_decks/orthogonal_cutting/cutting.py' --variant coarse --h 0.10 --material aisi4340 --run --check-chip continuous --kerf '$<TARGET_FILE:kerf>' --out '${CMAKE_CURRENT_BINARY_DIR}/runs/orthogonal_cutting/coarse_steel'")
set_tests_properties(regression.orthogonal_cutting.coarse_steel PROPERTIES LABELS "regression;correspondence" TIMEOUT 900)

# LCM disc cutter (issue 5), the suite-sized variant: narrow-coarse (dx = 10 mm, 1,440 points,
# about 50 s on 2 ranks) at p = 6 mm with the paper's critical stretch. The sweep command runs end
# to end; every force sample is finite, the rolling/normal ratio is of the CSM's order, the side
# force keeps the symmetry, and the mean normal force stays within [600, 1200] kN: Kerf's own
# 826 kN (serial) and 891 kN (2 ranks), a regression band, not a physical one (at this spacing the
# force is 4 times the CSM band: input_decks/lcm_disc_cutter/README.md).
function(kerf_lcm_test name)  # extra arguments: lcm.py's options after the common ones
  string(REPLACE ";" " " options "${ARGN}")
  add_test(NAME regression.lcm_disc_cutter.${name}
           COMMAND bash -c "py=python3; [ -x /usr/bin/python3 ] && py=/usr/bin/python3; \"$py\" '${CMAKE_SOURCE_DIR}/input_decks/lcm_disc_cutter/lcm.py' --variant narrow-coarse --pen 6 --speed 10 --np 2 --no-plot ${options} --kerf '$<TARGET_FILE:kerf>' --out '${CMAKE_CURRENT_BINARY_DIR}/runs/lcm_disc_cutter/${name}'")
  set_tests_properties(regression.lcm_disc_cutter.${name} PROPERTIES LABELS "regression;tools" PROCESSORS 2 TIMEOUT 600)
endfunction()
kerf_lcm_test(narrow_coarse --check 600 1200)
# The same with Pals (the paper's material) under critical-stretch damage: it blew up within
# 3.7 ms before the admissibility rule for recomputed multipliers (docs/behaviour.md, Pals); the
# band [150, 600] kN is around Kerf's own 331 kN on 2 ranks (regression, not physics).
kerf_lcm_test(narrow_coarse_pals --material pals --check 150 600)
# The sweep's machinery (input_decks/lcm_disc_cutter/test_lcm.py): the steady window's batch-means
# standard error, the lattice phases' and draws' averages and the weighted trend against
# hand-computed values, the phase's deck, a tiny sweep at two phases on two jobs that --reuse
# takes back unrun, and one at two draws.
add_test(NAME regression.lcm_disc_cutter.sweep_machinery
         COMMAND bash -c "py=python3; [ -x /usr/bin/python3 ] && py=/usr/bin/python3; KERF='$<TARGET_FILE:kerf>' \"$py\" '${CMAKE_SOURCE_DIR}/input_decks/lcm_disc_cutter/test_lcm.py'")
set_tests_properties(regression.lcm_disc_cutter.sweep_machinery PROPERTIES LABELS "regression;tools" PROCESSORS 2 TIMEOUT 300)

# Rigid tools: reactions against mechanics (weight on a floor, rolling vs sliding friction).
add_test(NAME regression.tools.mechanics
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/run_tools.sh $<TARGET_FILE:kerf> ${KERF_MPIEXEC}
                 ${CMAKE_CURRENT_BINARY_DIR}/runs/tools/mechanics)
set_tests_properties(regression.tools.mechanics PROPERTIES LABELS "regression;tools" PROCESSORS 2 TIMEOUT 600)
