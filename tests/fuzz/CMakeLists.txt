# Fuzz targets for the three readers of user files (tests/fuzz/README.md). Without
# MOORFARM_FUZZ each links the standalone driver, and ctest runs the seeds, the kept
# regression inputs and a fixed count of deterministic mutants; with it (clang) each is a
# libFuzzer binary for the long coverage-guided runs.
foreach(target farm_reader deck_import job)
  add_executable(fuzz_${target} fuzz_${target}.cpp FuzzTarget.cpp)
  target_link_libraries(fuzz_${target} PRIVATE moorfarm_core)
  target_include_directories(fuzz_${target} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(fuzz_${target} PRIVATE MOORFARM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  if(MOORFARM_FUZZ)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  else()
    target_sources(fuzz_${target} PRIVATE StandaloneMain.cpp)
  endif()
endforeach()

if(NOT MOORFARM_FUZZ)
  set(fuzz_dir ${PROJECT_SOURCE_DIR}/tests/fuzz)
  set(fuzz_tmp ${CMAKE_CURRENT_BINARY_DIR}/findings)
  file(MAKE_DIRECTORY ${fuzz_tmp})
  # Mutant counts sized to about 30 s each on one core of the CI machine (README build).
  add_test(NAME fuzz.farm_reader COMMAND fuzz_farm_reader --runs 20000 --seed 1 --crash-dir ${fuzz_tmp}
           ${PROJECT_SOURCE_DIR}/farm ${PROJECT_SOURCE_DIR}/configs ${fuzz_dir}/regressions/farm_reader)
  add_test(NAME fuzz.deck_import COMMAND fuzz_deck_import --runs 20000 --seed 1 --crash-dir ${fuzz_tmp}
           ${PROJECT_SOURCE_DIR}/tests/decks ${fuzz_dir}/regressions/deck_import)
  add_test(NAME fuzz.job COMMAND fuzz_job --runs 5000 --seed 1 --crash-dir ${fuzz_tmp}
           ${PROJECT_SOURCE_DIR}/jobs/monte_carlo.yaml ${PROJECT_SOURCE_DIR}/jobs/sea_states.yaml
           ${PROJECT_SOURCE_DIR}/tests/jobs ${fuzz_dir}/regressions/job)
  set_tests_properties(fuzz.farm_reader fuzz.deck_import fuzz.job PROPERTIES LABELS fuzz TIMEOUT 600)
endif()
