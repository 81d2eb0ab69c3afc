# Hooke's tests. Labels by how a test runs: unit (no MPI), mpi (run through mpiexec on 1 and 2
# ranks), cli (the hooke executable); by what it checks: see hooke_label_tests below, and
# example, regression (reference cases from an independent solver), hard, failures (faults
# injected on one rank).

find_package(GTest REQUIRED)
set(HOOKE_TESTS_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
# Debian's Python, which has the python3-numpy that scripts/install-deps.sh installs.
if(EXISTS /usr/bin/python3 AND NOT Python3_EXECUTABLE)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter)

# Open MPI refuses to run as root (CI, containers) unless told it may.
set(HOOKE_TEST_ENV OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
    OMPI_MCA_rmaps_base_oversubscribe=1)
set(HOOKE_MPIEXEC ${MPIEXEC_EXECUTABLE} --oversubscribe ${MPIEXEC_NUMPROC_FLAG})
# Under the sanitizers (HOOKE_SANITIZE) any report ends the program with an error, so it fails
# the test. Leaks are checked where MPI is not started: Open MPI leaves allocations behind at
# MPI_Finalize on purpose, in components it has unloaded and libraries without frame pointers,
# so their stacks can be neither told from Hooke's nor suppressed by name.
set(HOOKE_UNIT_ENV)
if(HOOKE_SANITIZE)
  set(ubsan "UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1")
  set(HOOKE_UNIT_ENV "ASAN_OPTIONS=halt_on_error=1:detect_leaks=1" ${ubsan})
  list(APPEND HOOKE_TEST_ENV "ASAN_OPTIONS=halt_on_error=1:detect_leaks=0" ${ubsan})
endif()

add_library(hooke_test_support STATIC support/scene_fixture.cpp)
target_include_directories(hooke_test_support PUBLIC support)
target_link_libraries(hooke_test_support PUBLIC hooke hooke_trilinos GTest::gtest
  PRIVATE hooke_warnings)
target_compile_definitions(hooke_test_support PUBLIC
  HOOKE_PARAMS_DIR="${HOOKE_PARAMS_DIR}" HOOKE_TESTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

# hooke_mpi_test(name RANKS 1 2 SOURCES ...): one GoogleTest binary, one test per rank count.
function(hooke_mpi_test name)
  cmake_parse_arguments(T "" "" "RANKS;SOURCES;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES} support/mpi_main.cpp)
  target_link_libraries(${name} PRIVATE hooke_test_support hooke_warnings)
  foreach(np IN LISTS T_RANKS)
    add_test(NAME ${name}.np${np} COMMAND ${HOOKE_MPIEXEC} ${np} $<TARGET_FILE:${name}>)
    set_tests_properties(${name}.np${np} PROPERTIES LABELS "mpi;${T_LABELS}" PROCESSORS ${np}
      ENVIRONMENT "${HOOKE_TEST_ENV}" TIMEOUT 600)
  endforeach()
endfunction()

add_executable(hooke_unit_tests
  unit/test_network_files.cpp unit/test_generators.cpp unit/test_output_writers.cpp
  unit/test_mesh_files.cpp unit/test_mpi_start.cpp unit/test_preconditioner_reuse.cpp
  core/test_spring_law.cpp core/test_parameters.cpp)
target_link_libraries(hooke_unit_tests PRIVATE hooke GTest::gtest_main hooke_warnings)
add_test(NAME unit COMMAND hooke_unit_tests)
set_tests_properties(unit PROPERTIES LABELS unit ENVIRONMENT "${HOOKE_UNIT_ENV}")

hooke_mpi_test(test_numerics RANKS 1 2 SOURCES
  core/test_jacobian_fd.cpp core/test_two_node_recurrence.cpp core/test_conservation.cpp
  core/test_effects.cpp core/test_integrator_order.cpp core/test_linear_solver.cpp
  core/test_block_gauss_seidel.cpp)
hooke_mpi_test(test_rank_agreement RANKS 2 SOURCES core/test_rank_agreement.cpp LABELS regression)
hooke_mpi_test(test_network_part RANKS 1 2 3 4 SOURCES core/test_network_part.cpp)
hooke_mpi_test(test_root_stream RANKS 1 2 3 SOURCES core/test_root_stream.cpp)

# hooke_case_test(name CASE case [RANKS n] [LABELS ...] [EXTRA hooke arguments...]): hooke on
# tests/reference/<case>, its final state compared with the independent solver's by
# tools/check_case.py (EXPECT_MISMATCH: the checker's must-fail twin).
function(hooke_case_test name)
  cmake_parse_arguments(T "EXPECT_MISMATCH" "CASE;RANKS" "LABELS;EXTRA" ${ARGN})
  set(command ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/check_case.py
    --hooke $<TARGET_FILE:hooke_app> --case ${CMAKE_CURRENT_SOURCE_DIR}/reference/${T_CASE})
  set(processors 1)
  if(T_RANKS)
    list(APPEND command
      "--launcher=${MPIEXEC_EXECUTABLE} --oversubscribe ${MPIEXEC_NUMPROC_FLAG} ${T_RANKS}")
    set(processors ${T_RANKS})
  endif()
  foreach(argument IN LISTS T_EXTRA)
    list(APPEND command "--extra=${argument}")
  endforeach()
  if(T_EXPECT_MISMATCH)
    list(APPEND command --expect-mismatch)
  endif()
  add_test(NAME ${name} COMMAND ${command})
  set_tests_properties(${name} PROPERTIES LABELS "${T_LABELS}" PROCESSORS ${processors}
    ENVIRONMENT "${HOOKE_TEST_ENV}")
endfunction()

# The reference cases, on 1 and 2 ranks: backward Euler with springs only, then with pins,
# gravity and dashpots; BDF2 with pins, gravity and point loads.
foreach(case random_network free_floating compressed_mild single_spring hanging_chain cloth
             dashpot_beam bdf2_cloth bdf2_cloth_forces)
  foreach(np 1 2)
    hooke_case_test(reference.${case}.np${np} CASE ${case} RANKS ${np} LABELS regression mpi)
  endforeach()
endforeach()

# Dashpots with their exact (unsymmetric) tangent, solved by GMRES.
hooke_case_test(reference.dashpot_beam.exact-tangent CASE dashpot_beam LABELS regression
  EXTRA --set "Scene/Effects/Dashpots/Tangent=Exact"
    --linear-solver ${HOOKE_PARAMS_DIR}/linear-solver/gmres-sgs.xml)
# The check's must-fail twin: a time step 1 % off the reference's must fail the comparison.
hooke_case_test(reference.single_spring.must-fail CASE single_spring LABELS regression
  EXPECT_MISMATCH EXTRA --set "Time Integration/Time Step=0.0202")

# Every linear-solver preset reaches the reference answer of a compressed case; the direct
# solve only on one rank, and on two it must refuse with a message.
foreach(preset cg-block-sgs cg-jacobi cg-sgs cg-two-stage-sgs cg-chebyshev cg-riluk cg-muelu cg-muelu-unsmoothed gmres-sgs
    direct-klu2)
  set(ranks 1 2)
  if(preset STREQUAL "direct-klu2")
    set(ranks 1)
  endif()
  foreach(np IN LISTS ranks)
    hooke_case_test(preset.${preset}.np${np} CASE compressed_mild RANKS ${np} LABELS cli mpi
      EXTRA --linear-solver ${HOOKE_PARAMS_DIR}/linear-solver/${preset}.xml)
  endforeach()
endforeach()

# A straight chain long enough for MueLu's coarse levels: its near-null space has no rotation
# about the chain's axis (a zero column, which MueLu refused with exit 3).
add_test(NAME preset.cg-muelu.straight-chain
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/check_run.py --nodes 2000
    --steps 2 -- $<TARGET_FILE:hooke_app> ${PROJECT_SOURCE_DIR}/examples/01-hanging-chain.xml
    --linear-solver ${HOOKE_PARAMS_DIR}/linear-solver/cg-muelu.xml
    --set "Scene/Generator/Nodes X=2000" --set "Time Integration/Number of Steps=2"
    --set "Output/VTK Every=0")
set_tests_properties(preset.cg-muelu.straight-chain PROPERTIES LABELS cli
  ENVIRONMENT "${HOOKE_TEST_ENV}")
# MueLu's hierarchy (the list the default chooses) is kept across Newton iterations and steps,
# and the answer is CG + block SGS's.
add_test(NAME solver.muelu-kept
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/check_reuse.py
    --hooke $<TARGET_FILE:hooke_app>
    --preset ${HOOKE_PARAMS_DIR}/linear-solver/cg-muelu-unsmoothed.xml)
set_tests_properties(solver.muelu-kept PROPERTIES LABELS "cli;mpi" PROCESSORS 2
  ENVIRONMENT "${HOOKE_TEST_ENV}")
# Hooke's default linear solver is chosen for the step, says so, and a scene's own is kept.
add_test(NAME solver.default-choice
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/check_solver_choice.py
    --hooke $<TARGET_FILE:hooke_app> --preset ${HOOKE_PARAMS_DIR}/linear-solver/cg-block-sgs.xml)
set_tests_properties(solver.default-choice PROPERTIES LABELS "cli;mpi" PROCESSORS 2
  ENVIRONMENT "${HOOKE_TEST_ENV}")

function(hooke_expect_error name)
  cmake_parse_arguments(T "FAILED_RUN;KEEP_OUTPUT_DIR" "EXIT;RANKS" "CONTAINS;ARGS" ${ARGN})
  set(contains)
  if(T_FAILED_RUN)
    list(APPEND contains "--failed-run")
  endif()
  if(T_KEEP_OUTPUT_DIR)
    list(APPEND contains "--keep-output-dir")
  endif()
  foreach(text IN LISTS T_CONTAINS)
    list(APPEND contains "--contains=${text}")
  endforeach()
  add_test(NAME ${name}
    COMMAND ${Python3_EXECUTABLE} ${HOOKE_TESTS_SOURCE_DIR}/tools/expect_error.py
      --exit ${T_EXIT} ${contains} --
      ${HOOKE_MPIEXEC} ${T_RANKS} $<TARGET_FILE:hooke_app> ${T_ARGS})
  # mpirun waits 2 s after a rank's non-zero exit before it kills the others, which have all
  # ended by then (ExitAgreement): not a wait these tests need.
  set_tests_properties(${name} PROPERTIES LABELS cli PROCESSORS ${T_RANKS}
    ENVIRONMENT "${HOOKE_TEST_ENV};OMPI_MCA_odls_base_sigkill_timeout=0")
endfunction()

set(bad ${CMAKE_CURRENT_SOURCE_DIR}/cli/bad)
# MueLu's direct coarse solve on two ranks: right only on levels Hooke puts on one rank, so
# refused where the user's repartition keys would spread them again.
hooke_expect_error(cli.muelu-direct-coarse-repartition EXIT 1 RANKS 2
  ARGS ${CMAKE_CURRENT_SOURCE_DIR}/reference/compressed_mild/scene.xml
       --linear-solver ${HOOKE_PARAMS_DIR}/linear-solver/cg-muelu.xml
       --set "Linear Solver/Preconditioner Types/MueLu/repartition: start level=2"
  CONTAINS "'repartition: start level' would change")
hooke_expect_error(cli.exact-dashpots-with-cg EXIT 1 RANKS 1
  ARGS ${CMAKE_CURRENT_SOURCE_DIR}/reference/dashpot_beam/scene.xml
       --set "Scene/Effects/Dashpots/Tangent=Exact"
  CONTAINS "Dashpots" "unsymmetric" "gmres-sgs.xml")
hooke_expect_error(cli.unknown-effect EXIT 1 RANKS 1
  ARGS ${bad}/unknown-effect.xml CONTAINS "unknown-effect.xml:5" "Scene/Effects/Gravityy" "'Gravity'" "'Ground'")
hooke_expect_error(cli.direct-on-two-ranks EXIT 1 RANKS 2
  ARGS ${CMAKE_CURRENT_SOURCE_DIR}/reference/compressed_mild/scene.xml
       --linear-solver ${HOOKE_PARAMS_DIR}/linear-solver/direct-klu2.xml
  CONTAINS "Amesos2" "more than one MPI rank")

# The README's default scene, as the README runs it, on 1 and 2 ranks.
foreach(np 1 2)
  add_test(NAME default-scene.np${np}
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/check_run.py
      --nodes 4096 --steps 40 --vtk 5 --
      ${HOOKE_MPIEXEC} ${np} $<TARGET_FILE:hooke_app>)
  set_tests_properties(default-scene.np${np} PROPERTIES LABELS cli PROCESSORS ${np}
    ENVIRONMENT "${HOOKE_TEST_ENV}")
endforeach()

add_test(NAME cli.print-valid-parameters COMMAND hooke_app --print-valid-parameters)
set_tests_properties(cli.print-valid-parameters PROPERTIES LABELS cli ENVIRONMENT "${HOOKE_TEST_ENV}"
  PASS_REGULAR_EXPRESSION "name=\"Relative Tolerance\".*name=\"Convergence Tolerance\"")

# IBAMR's reading rules (README, File formats): a structure IBAMR reads runs, each departure from a
# strict reading named with file and line, and the file Hooke does not read named too.
add_test(NAME cli.ibamr-rules
  COMMAND ${HOOKE_MPIEXEC} 2 $<TARGET_FILE:hooke_app>
    ${CMAKE_CURRENT_SOURCE_DIR}/cli/ibamr-rules/scene.xml
    --output-dir ${CMAKE_CURRENT_BINARY_DIR}/cli-ibamr-rules)
set_tests_properties(cli.ibamr-rules PROPERTIES LABELS cli PROCESSORS 2
  ENVIRONMENT "${HOOKE_TEST_ENV}" PASS_REGULAR_EXPRESSION
  "chain.vertex:3: 4 values.*chain.vertex:6: 1 data line after the 4 vertices.*chain.spring:3: force-function index '1'.*chain.spring:5: 1 data line after the 3 springs.*chain.rod lies next to the vertex file.*hooke: 2 steps of 4 nodes on 2 rank")

# The NOX sublist is handed to NOX as it is: a backtracking line search reaches the same answer.
hooke_case_test(reference.compressed_mild.backtrack CASE compressed_mild LABELS regression cli
  EXTRA --set "Nonlinear Solver/NOX/Line Search/Method=Backtrack")

# Every example runs, shortened to 5 steps; the lattice also on 2 ranks (06-two-ranks.sh).
foreach(example 01-hanging-chain.xml 02-cloth-drape.xml 03-lattice-on-ground.xml
                04-ibamr-wheel/scene.xml 05-compressed-lattice.xml 07-ibamr-filament/scene.xml
                08-cross-linked-filaments/scene.xml 09-cloth-drape.yaml 10-mesh-ball/scene.xml
                11-mesh-cloth/scene.xml 13-explicit-chain.xml)
  string(REGEX REPLACE "[/.]" "-" name ${example})
  add_test(NAME example.${name}
    COMMAND $<TARGET_FILE:hooke_app> ${PROJECT_SOURCE_DIR}/examples/${example}
      --set "Time Integration/Number of Steps=5"
      --output-dir ${CMAKE_CURRENT_BINARY_DIR}/example-output/${name})
  set_tests_properties(example.${name} PROPERTIES LABELS example
    ENVIRONMENT "${HOOKE_TEST_ENV}" PASS_REGULAR_EXPRESSION "hooke: 5 steps")
endforeach()
# A structure's number key the scene does not give takes its type from the valid list.
add_test(NAME example.08-set-structure-key
  COMMAND $<TARGET_FILE:hooke_app> ${PROJECT_SOURCE_DIR}/examples/08-cross-linked-filaments/scene.xml
    --set "Time Integration/Number of Steps=5"
    --set "Scene/Structures/lower/Uniform Spring Stiffness=3000"
    --output-dir ${CMAKE_CURRENT_BINARY_DIR}/example-output/08-set-structure-key)
set_tests_properties(example.08-set-structure-key PROPERTIES LABELS example
  ENVIRONMENT "${HOOKE_TEST_ENV}" PASS_REGULAR_EXPRESSION "hooke: 5 steps of 66 nodes")
add_test(NAME example.06-two-ranks
  COMMAND bash ${PROJECT_SOURCE_DIR}/examples/06-two-ranks.sh
    --set "Time Integration/Number of Steps=5"
    --output-dir ${CMAKE_CURRENT_BINARY_DIR}/example-output/06-two-ranks)
set_tests_properties(example.06-two-ranks PROPERTIES LABELS "example;mpi" PROCESSORS 2
  ENVIRONMENT "HOOKE=$<TARGET_FILE:hooke_app>;${HOOKE_TEST_ENV}"
  PASS_REGULAR_EXPRESSION "hooke: 5 steps of 1000 nodes on 2 rank")

# The hard-case suite (tests/hard/README.md): each case converges every step on 1 and 2 ranks
# with the default settings, and meets its checks.json.
foreach(case stiffness_ratio mass_ratio large_dt all_compressed near_coincident zero_rest_length
             long_run whipping_chain)
  foreach(np 1 2)
    add_test(NAME hard.${case}.np${np}
      COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/check_hard.py
        --hooke $<TARGET_FILE:hooke_app> --case ${CMAKE_CURRENT_SOURCE_DIR}/hard/${case}
        "--launcher=${MPIEXEC_EXECUTABLE} --oversubscribe ${MPIEXEC_NUMPROC_FLAG} ${np}")
    set_tests_properties(hard.${case}.np${np} PROPERTIES LABELS "hard;mpi" PROCESSORS ${np}
      ENVIRONMENT "${HOOKE_TEST_ENV}" TIMEOUT 900)
  endforeach()
endforeach()
hooke_mpi_test(test_hard_path RANKS 1 2 SOURCES hard/test_indefinite.cpp LABELS hard)
# ... and the suite shows the failure it guards against: the exact tangent with CG alone breaks
# down on the all-compressed case, and the run stops cleanly with exit code 2 and a message.
hooke_expect_error(hard.all_compressed.exact-tangent-fails FAILED_RUN EXIT 2 RANKS 1
  ARGS ${CMAKE_CURRENT_SOURCE_DIR}/hard/all_compressed/scene.xml
       --set "Nonlinear Solver/Tangent=Exact" --set "Time Integration/Maximum Step Halvings=0"
       --set "Nonlinear Solver/Indefinite Solver=None"
       --set "Nonlinear Solver/Trust-Region Iterations=0"
  CONTAINS "step 1" "the linear solve broke down" "last good state (step 0" "checkpoint.hkp")
# Both initial guesses reach the reference root.
hooke_case_test(reference.random_network.inertial-guess CASE random_network
  LABELS regression hard EXTRA --set "Nonlinear Solver/Initial Guess=Inertial Predictor")

# cmake --install, then a program built against the installed package (examples/library).
add_test(NAME install.library-example
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/check_install.sh ${PROJECT_BINARY_DIR}
    ${PROJECT_SOURCE_DIR})
set_tests_properties(install.library-example PROPERTIES LABELS cli ENVIRONMENT "${HOOKE_TEST_ENV}"
  PASS_REGULAR_EXPRESSION "free end at z = -0\\.[0-9]+" TIMEOUT 600)

# What a new user does first: progress through a pipe, a terminal and mpiexec; a finished run
# continued; the summary's provenance; arrays by --set; a run's end as the next one's start
# (tools/check_user_paths.py).
foreach(case progress-pipe progress-pty progress-mpiexec continue-finished provenance set-array
        end-is-start)
  add_test(NAME user.${case}
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/check_user_paths.py
      --hooke $<TARGET_FILE:hooke_app> --mpiexec ${MPIEXEC_EXECUTABLE} --case ${case})
  set_tests_properties(user.${case} PROPERTIES LABELS cli ENVIRONMENT "${HOOKE_TEST_ENV}"
    TIMEOUT 600)
endforeach()
set_tests_properties(user.progress-mpiexec PROPERTIES PROCESSORS 2)

# Edge cases of the command line, the inputs, the output paths and the checkpoint
# (tools/check_edges.py; docs/reliability.md), on 1 and 2 ranks.
foreach(np 1 2)
  add_test(NAME edges.np${np}
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/check_edges.py
      --hooke $<TARGET_FILE:hooke_app> --mpiexec ${MPIEXEC_EXECUTABLE} --ranks ${np})
  set_tests_properties(edges.np${np} PROPERTIES LABELS "cli;mpi" PROCESSORS ${np}
    ENVIRONMENT "${HOOKE_TEST_ENV}" TIMEOUT 600)
endforeach()

# Failure injection (tests/failures/README.md): a failure on any rank ends every rank in time,
# with the right exit code, and what was written stays whole. Exit 77: the machine cannot host
# the case (no tmpfs mount, no MPI under a memory limit).
set(inject ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/failures/inject.py
  --hooke $<TARGET_FILE:hooke_app> --mpiexec ${MPIEXEC_EXECUTABLE})
foreach(case_ranks frame-unwritable:1 frame-unwritable:2 frame-unwritable:3
        files-on-rank0-only:2 files-on-rank0-only:3 files-on-rank1-only:2 files-on-rank1-only:3
        full-disk:1 full-disk:2 full-disk:3 file-size-limit:1 file-size-limit:2
        file-size-limit:3 rank1-out-of-memory:2 rank1-out-of-memory:3)
  string(REPLACE ":" ";" parts ${case_ranks})
  list(GET parts 0 case)
  list(GET parts 1 np)
  add_test(NAME failures.${case}.np${np} COMMAND ${inject} --case ${case} --ranks ${np})
  set_tests_properties(failures.${case}.np${np} PROPERTIES LABELS "failures;mpi"
    PROCESSORS ${np} ENVIRONMENT "${HOOKE_TEST_ENV}" SKIP_RETURN_CODE 77 TIMEOUT 900)
endforeach()

# The modules include only those below them (docs/architecture.md); the twin proves the check
# can fail, on a core header that includes the scene module.
add_test(NAME house.include-direction
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/check_includes.py
    --root ${PROJECT_SOURCE_DIR})
add_test(NAME house.include-direction.must-fail
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/check_includes.py
    --root ${CMAKE_CURRENT_SOURCE_DIR}/tools/fixtures/backward-include)
set_tests_properties(house.include-direction.must-fail PROPERTIES PASS_REGULAR_EXPRESSION
  "core includes hooke/scene/scene.hpp, a module above it.*1 includes against")
# The Python tools, benches and scripts are Ruff-clean (scripts/ruff/lint.js; Ruff comes with
# scripts/install-deps.sh, and its absence fails the test).
find_program(HOOKE_NODE node)
if(HOOKE_NODE)
  add_test(NAME house.python-lint COMMAND ${HOOKE_NODE} ${PROJECT_SOURCE_DIR}/scripts/ruff/lint.js)
  # Its twin: a file with an unused import (not .py, so the lint of the tracked files skips it).
  add_test(NAME house.python-lint.must-fail COMMAND ${HOOKE_NODE}
    ${PROJECT_SOURCE_DIR}/scripts/ruff/lint.js
    ${CMAKE_CURRENT_SOURCE_DIR}/tools/fixtures/lint/unused-import.py.txt)
  set_tests_properties(house.python-lint.must-fail PROPERTIES LABELS unit PASS_REGULAR_EXPRESSION
    "unused-import.py.txt:2:8: F401 `os` imported but unused.*1 findings")
else()
  add_test(NAME house.python-lint COMMAND sh -c
    "echo 'house.python-lint: no node; run scripts/install-deps.sh' >&2; exit 1")
endif()
set_tests_properties(house.include-direction house.include-direction.must-fail
  house.python-lint PROPERTIES LABELS unit)

# docs/scene-format.md is what --print-valid-parameters says, not a copy that can drift.
add_test(NAME docs.scene-format
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/scene_format.py
    --hooke $<TARGET_FILE:hooke_app> --check)
set_tests_properties(docs.scene-format PROPERTIES LABELS cli ENVIRONMENT "${HOOKE_TEST_ENV}")

# A scene in YAML is the same scene as in XML: the same resolved list, bit-identical results,
# on 1 and 2 ranks.
foreach(np 1 2)
  add_test(NAME yaml.same-as-xml.np${np}
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/check_yaml.py
      --hooke $<TARGET_FILE:hooke_app>
      "--launcher=${MPIEXEC_EXECUTABLE} --oversubscribe ${MPIEXEC_NUMPROC_FLAG} ${np}"
      --xml ${PROJECT_SOURCE_DIR}/examples/02-cloth-drape.xml
      --yaml ${PROJECT_SOURCE_DIR}/examples/09-cloth-drape.yaml
      -- --set "Time Integration/Number of Steps=5")
  set_tests_properties(yaml.same-as-xml.np${np} PROPERTIES LABELS cli PROCESSORS ${np}
    ENVIRONMENT "${HOOKE_TEST_ENV}")
endforeach()
# Meshes as networks, checked against the mesh files read independently: the edges, the lumped
# masses, a Box of pinned nodes, the momentum in free fall; on 1 and 2 ranks.
foreach(np 1 2)
  set(launcher "--launcher=${MPIEXEC_EXECUTABLE} --oversubscribe ${MPIEXEC_NUMPROC_FLAG} ${np}")
  add_test(NAME mesh.tetrahedra-fall.np${np}
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/check_mesh.py
      --hooke $<TARGET_FILE:hooke_app> ${launcher}
      --scene ${CMAKE_CURRENT_SOURCE_DIR}/scenes/mesh-ball-fall.yaml
      --mesh ${PROJECT_SOURCE_DIR}/examples/10-mesh-ball/ball.vtk --density 1000 --fall)
  add_test(NAME mesh.triangles-box.np${np}
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/check_mesh.py
      --hooke $<TARGET_FILE:hooke_app> ${launcher}
      --scene ${CMAKE_CURRENT_SOURCE_DIR}/scenes/mesh-cloth-box.yaml
      --mesh ${PROJECT_SOURCE_DIR}/examples/11-mesh-cloth/cloth.obj --density 0.2
      --box -1 -0.001 -1 1 0.001 1)
  add_test(NAME mesh.triangles-group.np${np}
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/check_mesh.py
      --hooke $<TARGET_FILE:hooke_app> ${launcher}
      --scene ${PROJECT_SOURCE_DIR}/examples/11-mesh-cloth/scene.xml
      --mesh ${PROJECT_SOURCE_DIR}/examples/11-mesh-cloth/cloth.obj --density 0.2
      --group clamped)
  set_tests_properties(mesh.tetrahedra-fall.np${np} mesh.triangles-box.np${np}
    mesh.triangles-group.np${np} PROPERTIES
    LABELS cli PROCESSORS ${np} ENVIRONMENT "${HOOKE_TEST_ENV}")
endforeach()

# The Python module: against the command line, on 1 rank; 2 ranks against 1.
if(HOOKE_PYTHON)
  set(python_env "${HOOKE_TEST_ENV};PYTHONPATH=${PROJECT_BINARY_DIR}/python")
  set(python_reference ${CMAKE_CURRENT_BINARY_DIR}/python-positions.txt)
  add_test(NAME python.module
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/python/test_module.py
      --hooke $<TARGET_FILE:hooke_app> --save ${python_reference})
  add_test(NAME python.module.np2
    COMMAND ${HOOKE_MPIEXEC} 2 ${Python3_EXECUTABLE}
      ${CMAKE_CURRENT_SOURCE_DIR}/python/test_module.py --hooke $<TARGET_FILE:hooke_app>
      --reference ${python_reference})
  set_tests_properties(python.module PROPERTIES LABELS cli ENVIRONMENT "${python_env}"
    FIXTURES_SETUP python-reference)
  set_tests_properties(python.module.np2 PROPERTIES LABELS "cli;mpi" PROCESSORS 2
    ENVIRONMENT "${python_env}" FIXTURES_REQUIRED python-reference)
  add_test(NAME example.12-python
    COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/12-python/network_study.py)
  set_tests_properties(example.12-python PROPERTIES LABELS example ENVIRONMENT "${python_env}"
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} PASS_REGULAR_EXPRESSION "k =   1000: after 30 steps")
endif()

# A --linear-solver file in YAML is the same solver as its XML preset.
add_test(NAME yaml.linear-solver-file
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/check_yaml.py
    --hooke $<TARGET_FILE:hooke_app>
    --xml ${PROJECT_SOURCE_DIR}/examples/02-cloth-drape.xml
    --xml-solver ${PROJECT_SOURCE_DIR}/xml-params/linear-solver/cg-chebyshev.xml
    --yaml ${PROJECT_SOURCE_DIR}/examples/09-cloth-drape.yaml
    --yaml-solver ${CMAKE_CURRENT_SOURCE_DIR}/scenes/cg-chebyshev.yaml
    -- --set "Time Integration/Number of Steps=3")
set_tests_properties(yaml.linear-solver-file PROPERTIES LABELS cli ENVIRONMENT "${HOOKE_TEST_ENV}")

# The ParaView output, read back by VTK's own reader, on 1 and 2 ranks, and on 3 ranks cut by
# coordinates and renumbered, so that every rank sends rank 0 scattered runs of nodes and links
# (core/root_stream.hpp).
foreach(np 1 2 3)
  set(cut)
  if(np EQUAL 3)
    set(cut --set "Distribution/Partition=Coordinates" --set "Distribution/Renumber=RCM")
  endif()
  add_test(NAME vtk.read-back.np${np}
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/check_vtk.py
      "--launcher=${MPIEXEC_EXECUTABLE} --oversubscribe ${MPIEXEC_NUMPROC_FLAG} ${np}" --
      $<TARGET_FILE:hooke_app> ${PROJECT_SOURCE_DIR}/examples/02-cloth-drape.xml
      --set "Time Integration/Number of Steps=20" --set "Output/VTK Every=10" ${cut})
  set_tests_properties(vtk.read-back.np${np} PROPERTIES LABELS cli PROCESSORS ${np}
    ENVIRONMENT "${HOOKE_TEST_ENV}")
endforeach()

# Labels by what a test checks, beside those by how it runs (unit, mpi, cli): numerics (the
# mathematics: FD Jacobians, orders, conservation, reference and hard cases, roots), input (what
# bad or IBAMR input makes of a run), presets, restart (checkpoints, signals), smoke (the default
# scene, the examples, the installed library) and house (the code's own order).
function(hooke_label_tests)
  get_property(names DIRECTORY PROPERTY TESTS)
  foreach(name IN LISTS names)
    set(labels)
    if(name MATCHES "^(test_numerics|test_network_part|test_rank_agreement|test_hard_path|reference|root|hard|edges|mesh)[.]")
      list(APPEND labels numerics)
    endif()
    if(name MATCHES "^(bad-input|docs)[.]" OR name MATCHES
       "^cli[.](ibamr-rules|print-valid-parameters|unknown-effect|exact-dashpots-with-cg|direct-on-two-ranks)$")
      list(APPEND labels input)
    endif()
    if(name MATCHES "^preset[.]")
      list(APPEND labels presets)
    endif()
    if(name MATCHES "^(restart|signal)[.]" OR name STREQUAL "user.continue-finished")
      list(APPEND labels restart)
    endif()
    if(name MATCHES "^(default-scene|example|install)[.]")
      list(APPEND labels smoke)
    endif()
    if(name MATCHES "^house[.]")
      list(APPEND labels house)
    endif()
    if(labels)
      set_property(TEST ${name} APPEND PROPERTY LABELS ${labels})
    endif()
  endforeach()
endfunction()
add_subdirectory(bad-input)

# Checkpoint and restart (tools/check_restart.py): the cloth with BDF2, so that the
# integrator's history is part of it, stopped half-way and continued; `ARGS`: --set overrides.
function(hooke_restart_test name)
  add_test(NAME restart.${name}
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/check_restart.py
      --hooke $<TARGET_FILE:hooke_app> --mpiexec ${MPIEXEC_EXECUTABLE}
      --scene ${CMAKE_CURRENT_SOURCE_DIR}/reference/bdf2_cloth/scene.xml
      --other-scene ${CMAKE_CURRENT_SOURCE_DIR}/reference/cloth/scene.xml --steps 40 ${ARGN})
  set_tests_properties(restart.${name} PROPERTIES LABELS "cli;mpi" PROCESSORS 2
    ENVIRONMENT "${HOOKE_TEST_ENV}" TIMEOUT 600)
endfunction()
hooke_restart_test(bdf2_cloth)
# With adaptive steps: the controller's next step is part of the checkpoint. Frames every 20
# steps' worth of time make the uninterrupted run land on the half-way time too.
hooke_restart_test(bdf2_cloth_adaptive
  --set "Time Integration/Adaptive/Tolerance=1e-5" --set "Output/VTK Every=20")
# With Velocity Verlet: its history is the acceleration of the current state.
hooke_restart_test(verlet_cloth
  --set "Time Integration/Method=Velocity Verlet" --set "Time Integration/Time Step=0.001")
# Partitions by the network's shape (Distribution; tools/check_partition.py): a lattice in its
# own order and shuffled, every effect on, 1 to 4 ranks end at the same root in the input's
# numbering; a shuffled network is cut by its coordinates no worse than the ordered one's blocks;
# an ordered one keeps its blocks bit for bit; a shuffled one is renumbered, an ordered one not.
add_test(NAME partition.shuffled
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/check_partition.py
    --hooke $<TARGET_FILE:hooke_app> --mpiexec ${MPIEXEC_EXECUTABLE})
set_tests_properties(partition.shuffled PROPERTIES LABELS "numerics;mpi" PROCESSORS 2
  ENVIRONMENT "${HOOKE_TEST_ENV}" TIMEOUT 600)

# The effects' files of node records reach the owners of their nodes (tools/check_node_files.py):
# shuffled networks cut by coordinates end on 2 and 3 ranks where 1 rank ends, with its warnings.
add_test(NAME partition.node-files
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/check_node_files.py
    --hooke $<TARGET_FILE:hooke_app> --mpiexec ${MPIEXEC_EXECUTABLE})
set_tests_properties(partition.node-files PROPERTIES LABELS "numerics;mpi;input" PROCESSORS 2
  ENVIRONMENT "${HOOKE_TEST_ENV}" TIMEOUT 300)

# The benchmarks, tiny, so that they never rot (no timing is asserted).
add_test(NAME bench.accuracy
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/bench/accuracy.py --quick
    --hooke $<TARGET_FILE:hooke_app> --out ${CMAKE_CURRENT_BINARY_DIR}/bench-accuracy)
set_tests_properties(bench.accuracy PROPERTIES LABELS bench ENVIRONMENT "${HOOKE_TEST_ENV}"
  TIMEOUT 600)
add_test(NAME bench.partition
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/bench/partition.py --quick
    --hooke $<TARGET_FILE:hooke_app>)
set_tests_properties(bench.partition PROPERTIES LABELS bench PROCESSORS 2
  ENVIRONMENT "${HOOKE_TEST_ENV}" TIMEOUT 600)
add_test(NAME bench.mesh-reading
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/bench/mesh_reading.py --quick
    --hooke $<TARGET_FILE:hooke_app>)
set_tests_properties(bench.mesh-reading PROPERTIES LABELS bench PROCESSORS 2
  ENVIRONMENT "${HOOKE_TEST_ENV}" TIMEOUT 300)
# Hooke's start-up, its own runs only, on its generator (the peers' files and programs are
# outside the project).
add_test(NAME bench.startup
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/bench/startup.py --size 6 --rounds 1
    --programs hooke --generated --hooke $<TARGET_FILE:hooke_app>
    --runs ${CMAKE_CURRENT_BINARY_DIR}/bench-startup-runs --out ${CMAKE_CURRENT_BINARY_DIR}/bench-startup)
set_tests_properties(bench.startup PROPERTIES LABELS bench PROCESSORS 2
  ENVIRONMENT "${HOOKE_TEST_ENV}" TIMEOUT 300)
# The choice of preconditioner against both, on Hooke's generator (no files from ../shared).
add_test(NAME bench.solver-choice
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/bench/solver_choice.py --generated
    --sizes 6 --factors 10 --rounds 1 --hooke $<TARGET_FILE:hooke_app>
    --out ${CMAKE_CURRENT_BINARY_DIR}/bench-solver-choice)
set_tests_properties(bench.solver-choice PROPERTIES LABELS bench PROCESSORS 2
  ENVIRONMENT "${HOOKE_TEST_ENV}" TIMEOUT 300)
# The peers' programs are not built here (PETSc, Eigen): only the rendering of measured data.
add_test(NAME bench.peers
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/bench/peers.py
    --from-json ${PROJECT_SOURCE_DIR}/docs/performance/peers.json
    --out ${CMAKE_CURRENT_BINARY_DIR}/bench-peers)
set_tests_properties(bench.peers PROPERTIES LABELS bench TIMEOUT 120)
if(HOOKE_ENABLE_BENCH)
  add_test(NAME bench.performance
    COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/bench/performance.py --quick
      --build ${PROJECT_BINARY_DIR} --out ${CMAKE_CURRENT_BINARY_DIR}/bench-performance)
  set_tests_properties(bench.performance PROPERTIES LABELS bench PROCESSORS 2
    ENVIRONMENT "${HOOKE_TEST_ENV}" TIMEOUT 900)
endif()

# A signalled job stops after a whole step with a checkpoint, its outputs and the command that
# resumes it; resumed, it ends bit-identical to a run never stopped (tools/check_signal.py).
foreach(case mpiexec-sigterm rank-sigterm sigint)
  set(ranks 2)
  if(case STREQUAL "sigint")
    set(ranks 1)
  endif()
  add_test(NAME signal.${case}
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/check_signal.py
      --hooke $<TARGET_FILE:hooke_app> --mpiexec ${MPIEXEC_EXECUTABLE}
      --scene ${CMAKE_CURRENT_SOURCE_DIR}/reference/bdf2_cloth/scene.xml --case ${case})
  set_tests_properties(signal.${case} PROPERTIES LABELS "cli;mpi" PROCESSORS ${ranks}
    ENVIRONMENT "${HOOKE_TEST_ENV}" TIMEOUT 600)
endforeach()

# Converged must mean converged (issue 13; tests/hard/README.md, "Distance to the root"): the
# checked step of each case is judged by the exact-Newton distance of Hooke's answer to the
# step's root, rebuilt in numpy (tools/check_root.py; limits in the case's root.json), on 1 rank
# and on 2 ranks, whose answers must agree; no step may be sub-stepped. The checker itself is
# checked on reference cases (Hooke's answer there is at round-off) and by --self-test (an answer
# moved by 1e-6 L must measure 1e-6).
set(root_cases tied_sheet tied_sheet_damped disconnected heavy_particle heavy_particle_alone
    far_marker far_stiff_lattice huge_dt compressed_column ibamr_filament near_coincident
    singular_block stiff_whip reference/single_spring reference/cloth ground_impact
    reference/random_network)
foreach(case IN LISTS root_cases)
  if(case MATCHES "^reference/")
    set(folder ${CMAKE_CURRENT_SOURCE_DIR}/${case})
  else()
    set(folder ${CMAKE_CURRENT_SOURCE_DIR}/hard/${case})
  endif()
  string(REPLACE "/" "." name ${case})
  add_test(NAME root.${name}
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/check_root.py
      --hooke $<TARGET_FILE:hooke_app> --case ${folder} --compare-ranks
      "--launcher=${MPIEXEC_EXECUTABLE} --oversubscribe ${MPIEXEC_NUMPROC_FLAG} 1"
      "--rank-launcher=${MPIEXEC_EXECUTABLE} --oversubscribe ${MPIEXEC_NUMPROC_FLAG} 2")
  set_tests_properties(root.${name} PROPERTIES LABELS "hard;mpi" PROCESSORS 2
    ENVIRONMENT "${HOOKE_TEST_ENV}" TIMEOUT 300)
endforeach()
# Step 3 of the ground impact, whose contact the watchdog's unchecked full steps got wrong on 2
# ranks (the watchdog is off where an effect's tangent jumps).
add_test(NAME root.ground_impact.step-3
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/check_root.py
    --hooke $<TARGET_FILE:hooke_app> --case ${CMAKE_CURRENT_SOURCE_DIR}/hard/ground_impact
    --steps 3 --compare-ranks
    "--launcher=${MPIEXEC_EXECUTABLE} --oversubscribe ${MPIEXEC_NUMPROC_FLAG} 1"
    "--rank-launcher=${MPIEXEC_EXECUTABLE} --oversubscribe ${MPIEXEC_NUMPROC_FLAG} 2")
set_tests_properties(root.ground_impact.step-3 PROPERTIES LABELS "hard;mpi" PROCESSORS 2
  ENVIRONMENT "${HOOKE_TEST_ENV}" TIMEOUT 300)
# The trust region alone (Newton given 2 iterations fails from both guesses) reaches the root
# where the residual ends at its round-off (a 10^12 penalty) and at 10^4 x the explicit step.
foreach(case tied_sheet huge_dt)
  add_test(NAME root.${case}.trust-region
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/check_root.py
      --hooke $<TARGET_FILE:hooke_app> --case ${CMAKE_CURRENT_SOURCE_DIR}/hard/${case}
      --compare-ranks --extra=--set "--extra=Nonlinear Solver/Maximum Iterations=2"
      "--launcher=${MPIEXEC_EXECUTABLE} --oversubscribe ${MPIEXEC_NUMPROC_FLAG} 1"
      "--rank-launcher=${MPIEXEC_EXECUTABLE} --oversubscribe ${MPIEXEC_NUMPROC_FLAG} 2")
  set_tests_properties(root.${case}.trust-region PROPERTIES LABELS "hard;mpi" PROCESSORS 2
    ENVIRONMENT "${HOOKE_TEST_ENV}" TIMEOUT 300)
endforeach()
# CG + MueLu (smoothed and plain aggregation), its hierarchy kept across Newton iterations, on a
# tied sheet whose J is indefinite at first (a hierarchy built from it broke CG down at every
# iteration after it until it was built anew on failure).
foreach(preset cg-muelu cg-muelu-unsmoothed)
  add_test(NAME root.tied_sheet.${preset}
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/check_root.py
      --hooke $<TARGET_FILE:hooke_app> --case ${CMAKE_CURRENT_SOURCE_DIR}/hard/tied_sheet
      --compare-ranks --extra=--linear-solver
      --extra=${HOOKE_PARAMS_DIR}/linear-solver/${preset}.xml
      "--launcher=${MPIEXEC_EXECUTABLE} --oversubscribe ${MPIEXEC_NUMPROC_FLAG} 1"
      "--rank-launcher=${MPIEXEC_EXECUTABLE} --oversubscribe ${MPIEXEC_NUMPROC_FLAG} 2")
  set_tests_properties(root.tied_sheet.${preset} PROPERTIES LABELS "hard;mpi" PROCESSORS 2
    ENVIRONMENT "${HOOKE_TEST_ENV}" TIMEOUT 300)
endforeach()
add_test(NAME root.self-test
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/check_root.py
    --hooke $<TARGET_FILE:hooke_app> --case ${CMAKE_CURRENT_SOURCE_DIR}/reference/cloth --self-test
    "--launcher=${MPIEXEC_EXECUTABLE} --oversubscribe ${MPIEXEC_NUMPROC_FLAG} 1")
set_tests_properties(root.self-test PROPERTIES LABELS "hard;mpi" ENVIRONMENT "${HOOKE_TEST_ENV}")

# Nothing silent: a run that completes only by rejecting solves says so on its final line and
# under "warnings" (CG alone on the all-compressed case's exact tangent breaks down).
add_test(NAME hard.all_compressed.warnings
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/expect_warnings.py
    --contains "rejected solve" --contains "sub-steps" --
    $<TARGET_FILE:hooke_app> ${CMAKE_CURRENT_SOURCE_DIR}/hard/all_compressed/scene.xml
    --set "Nonlinear Solver/Tangent=Exact" --set "Nonlinear Solver/Indefinite Solver=None"
    --set "Nonlinear Solver/Trust-Region Iterations=0")
set_tests_properties(hard.all_compressed.warnings PROPERTIES LABELS "hard;cli"
  ENVIRONMENT "${HOOKE_TEST_ENV}")
# ... and a root that is a saddle is said to be one: the straight compressed column, probed
# with the exact tangent (Tangent = Exact and Projected probe every answer).
add_test(NAME hard.compressed_column.saddle
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/expect_warnings.py
    --contains "saddle point" --
    $<TARGET_FILE:hooke_app> ${CMAKE_CURRENT_SOURCE_DIR}/hard/compressed_column/scene.xml
    --set "Nonlinear Solver/Tangent=Exact")
set_tests_properties(hard.compressed_column.saddle PROPERTIES LABELS "hard;cli"
  ENVIRONMENT "${HOOKE_TEST_ENV}")
# Where every Newton path fails (near-coincident nodes), the trust region solves the step at its
# dt (root.near_coincident judges the answer) and says so; without it the step is cut.
foreach(twin "trust-region;200;trust-region method" "no-trust-region;0;sub-steps")
  list(GET twin 0 name)
  list(GET twin 1 iterations)
  list(GET twin 2 text)
  add_test(NAME hard.near_coincident.${name}
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/expect_warnings.py
      --contains "${text}" --
      $<TARGET_FILE:hooke_app> ${CMAKE_CURRENT_SOURCE_DIR}/hard/near_coincident/scene.xml
      --set "Time Integration/Number of Steps=1"
      --set "Nonlinear Solver/Trust-Region Iterations=${iterations}")
  set_tests_properties(hard.near_coincident.${name} PROPERTIES LABELS "hard;cli"
    ENVIRONMENT "${HOOKE_TEST_ENV}")
endforeach()

hooke_label_tests()
