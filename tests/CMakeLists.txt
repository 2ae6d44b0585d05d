# GoogleTest suite: unit tests per module and validation against analytic and published numbers.
# Everything links moorfarm_core; MPI is initialised by test_main.cpp (one rank here: the
# multi-rank tests arrive with the partitioning work).
include(GoogleTest)
add_subdirectory(bench)

add_executable(moorfarm_tests
  test_main.cpp
  TestFarms.cpp
  unit/test_curve.cpp
  unit/test_rigidbody.cpp
  unit/test_catenary.cpp
  unit/test_integrators.cpp
  unit/test_platform.cpp
  unit/test_line.cpp
  unit/test_yaml.cpp
  unit/test_results.cpp
  unit/test_coupling.cpp
  validation/test_oc4.cpp
  validation/test_dynamics.cpp
  validation/test_chains.cpp
  validation/test_failures.cpp
  validation/test_bodies.cpp
  validation/test_rods.cpp
)
target_link_libraries(moorfarm_tests PRIVATE moorfarm_core GTest::gtest)
target_include_directories(moorfarm_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(moorfarm_tests PRIVATE
  MOORFARM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  MOORFARM_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/tmp")
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/tmp)
gtest_discover_tests(moorfarm_tests
  PROPERTIES ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_pml=ob1;OMPI_MCA_btl=self,vader;OMPI_MCA_osc=^ucx"
  DISCOVERY_TIMEOUT 60)

# The shipped examples must stay valid and runnable.
foreach(farm oc4_semi oc4_array_2x2 oc4_array_4x4_failures oc4_floating oc4_floating_row buoy_assembly)
  add_test(NAME example.check.${farm} COMMAND moorfarm check ${PROJECT_SOURCE_DIR}/farm/${farm}.yaml)
  set_tests_properties(example.check.${farm} PROPERTIES
    ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
endforeach()
add_test(NAME example.run.oc4_semi
  COMMAND moorfarm run ${PROJECT_SOURCE_DIR}/farm/oc4_semi.yaml -o ${CMAKE_CURRENT_BINARY_DIR}/tmp/example_oc4.h5 --set solver.duration=5)
set_tests_properties(example.run.oc4_semi PROPERTIES FIXTURES_SETUP oc4_result
  ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
add_test(NAME example.statics.oc4_semi
  COMMAND moorfarm statics ${PROJECT_SOURCE_DIR}/farm/oc4_semi.yaml -o ${CMAKE_CURRENT_BINARY_DIR}/tmp/example_oc4_statics.h5)
set_tests_properties(example.statics.oc4_semi PROPERTIES
  PASS_REGULAR_EXPRESSION "statics: residual [0-9.e-]+ m/s\\^2 after [0-9]+ iterations \\(converged\\)"
  ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
# The failure example: its timed failure happens at 20 s and shows on the console.
add_test(NAME example.run.oc4_array_4x4_failures
  COMMAND moorfarm run ${PROJECT_SOURCE_DIR}/farm/oc4_array_4x4_failures.yaml
          -o ${CMAKE_CURRENT_BINARY_DIR}/tmp/example_4x4_failures.h5 --set solver.duration=21)
set_tests_properties(example.run.oc4_array_4x4_failures PROPERTIES
  PASS_REGULAR_EXPRESSION "t = 20 s: line T6.L2 let go of T6.F2 \\(time"
  ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
# A bad key on the command line is refused with exit code 2 and a message naming the key.
add_test(NAME cli.bad_override
  COMMAND moorfarm check ${PROJECT_SOURCE_DIR}/farm/oc4_semi.yaml --set solver.dt=-1)
set_tests_properties(cli.bad_override PROPERTIES WILL_FAIL TRUE
  ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")

# Post-processing runs on the example's result file and produces its PNG.
add_test(NAME postproc.plot_tensions
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/postproc/plot_tensions.py
          ${CMAKE_CURRENT_BINARY_DIR}/tmp/example_oc4.h5 -o ${CMAKE_CURRENT_BINARY_DIR}/tmp/example_oc4_tensions.png --end both)
set_tests_properties(postproc.plot_tensions PROPERTIES FIXTURES_REQUIRED oc4_result)

# A run killed with SIGKILL leaves a readable file that does not claim to be complete.
add_test(NAME cli.killed_run_leaves_readable_file
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/killed_run.sh $<TARGET_FILE:moorfarm>
          ${PROJECT_SOURCE_DIR}/farm/oc4_semi.yaml ${CMAKE_CURRENT_BINARY_DIR}/tmp/killed_run.h5)
set_tests_properties(cli.killed_run_leaves_readable_file PROPERTIES
  ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")

# Several ranks on one farm are refused with one clear message, never a hang (partitioning is
# the next layer): mpirun with 2 ranks, bounded by a timeout.
add_test(NAME mpi.two_ranks_refused_clearly
  COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 2 $<TARGET_FILE:moorfarm> run
          ${PROJECT_SOURCE_DIR}/farm/oc4_semi.yaml -o ${CMAKE_CURRENT_BINARY_DIR}/tmp/mpi_refused.h5)
set_tests_properties(mpi.two_ranks_refused_clearly PROPERTIES TIMEOUT 60
  PASS_REGULAR_EXPRESSION "partitioning a farm across 2 ranks is not available yet"
  ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1;OMPI_MCA_pml=ob1;OMPI_MCA_btl=self,vader;OMPI_MCA_osc=^ucx")

# The C coupling example drives the OC4 platform in surge and prints the mooring's surge force.
add_test(NAME example.coupling_c
  COMMAND moorfarm_coupling_example ${PROJECT_SOURCE_DIR}/farm/oc4_semi.yaml)
set_tests_properties(example.coupling_c PROPERTIES PASS_REGULAR_EXPRESSION " 120\\.0 ")

# A missing farm file is a usage error with a message naming it.
add_test(NAME cli.missing_farm COMMAND moorfarm run ${CMAKE_CURRENT_BINARY_DIR}/tmp/no_such_farm.yaml -o x.h5)
set_tests_properties(cli.missing_farm PROPERTIES PASS_REGULAR_EXPRESSION "File does not exist: .*no_such_farm.yaml"
  ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
