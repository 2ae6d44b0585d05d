cmake_minimum_required(VERSION 3.20)
project(moorfarm VERSION 0.1.0 LANGUAGES C CXX)

# Release unless told otherwise: the physics loops need -O2/-O3 to mean anything.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(MOORFARM_BUILD_TESTS "Build the GoogleTest suite" ON)
# Tuned for the machine that builds it, without AVX-512 unless asked. On the AMD EPYC (AVX-512)
# machines this project runs on, OC4 stepping (tests/bench/bench_builds.sh) takes 0.54 s with
# AVX-512, 0.57 s with -march=native -mno-avx512f and 0.84 s generic (SSE2): AVX-512 is within
# 5 %, not worth the clock penalty it carries on some Intel parts; README, "Performance".
# MOORFARM_NATIVE=OFF builds for any x86-64.
option(MOORFARM_NATIVE "Compile with -march=native" ON)
option(MOORFARM_AVX512 "With MOORFARM_NATIVE, let the compiler use AVX-512" OFF)
# A build for any x86-64 (MOORFARM_NATIVE=OFF) still runs its hot loops with AVX2 and FMA where
# the CPU has them: those functions are compiled for both and chosen when the program starts
# (core/Dispatch.hpp).
option(MOORFARM_DISPATCH "Without MOORFARM_NATIVE, compile the hot loops for x86-64-v3 too and pick at run time" ON)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(MPI REQUIRED COMPONENTS C CXX)
set(HDF5_PREFER_PARALLEL TRUE)
find_package(HDF5 REQUIRED COMPONENTS C)
if(NOT HDF5_IS_PARALLEL)
  message(FATAL_ERROR
    "moorfarm needs a parallel (MPI) HDF5, but CMake found a serial one (${HDF5_C_LIBRARIES}). "
    "On Debian install libhdf5-openmpi-dev, then reconfigure with `cmake --fresh`.")
endif()
find_package(yaml-cpp REQUIRED)
if(TARGET yaml-cpp AND NOT TARGET yaml-cpp::yaml-cpp)
  add_library(yaml-cpp::yaml-cpp ALIAS yaml-cpp)
endif()
# The Python package (src/python): pybind11 and Python's headers, Debian pybind11-dev and
# python3-dev.
option(MOORFARM_PYTHON "Build the moorfarm Python module" ON)
if(MOORFARM_PYTHON)
  # Debian's own Python, whose python3-h5py and python3-numpy the package and its tests use
  # (not another python3 first on PATH, such as a pyenv shim), unless told otherwise.
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 COMPONENTS Interpreter Development.Module)
  find_package(pybind11 CONFIG QUIET)
  if(NOT Python3_FOUND OR NOT pybind11_FOUND)
    message(FATAL_ERROR "moorfarm's Python module needs pybind11 and Python's headers (Debian: pybind11-dev "
                        "python3-dev); or configure with -DMOORFARM_PYTHON=OFF.")
  endif()
endif()
# The Fortran coupling module (src/api/moorfarm/moorfarm.f90) and its example: gfortran.
option(MOORFARM_FORTRAN "Build the Fortran coupling example" ON)
if(MOORFARM_FORTRAN)
  include(CheckLanguage)
  check_language(Fortran)
  if(NOT CMAKE_Fortran_COMPILER)
    message(FATAL_ERROR "moorfarm's Fortran coupling example needs a Fortran compiler (Debian: gfortran); "
                        "or configure with -DMOORFARM_FORTRAN=OFF.")
  endif()
  enable_language(Fortran)
endif()
find_package(CLI11 QUIET CONFIG)
if(NOT CLI11_FOUND AND NOT EXISTS /usr/include/CLI/CLI.hpp)
  message(FATAL_ERROR "moorfarm's command line needs CLI11 (Debian: libcli11-dev).")
endif()

# -fno-math-errno: sqrt inline, no errno path (nothing reads errno after math);
# -fno-trapping-math: nothing traps on floating-point exceptions, so GCC may compute both sides
# of a select (`ok ? a * b : c`) and the node loops become SIMD code; with the default it keeps
# them scalar branches (AVX-512 builds escaped this with masked instructions). Results are the
# same IEEE operations either way.
# -fopenmp-simd: honour `#pragma omp simd` on the node loops (no OpenMP runtime involved).
set(MOORFARM_OPT -fno-math-errno -fno-trapping-math -fopenmp-simd)
# The sanitizer build (`.ci/run --sanitize`): AddressSanitizer and UndefinedBehaviorSanitizer
# on everything, undefined behaviour fatal; Open MPI's own leaks are suppressed by name in
# .ci/lsan.supp, not by turning leak detection off.
option(MOORFARM_SANITIZE "Build with -fsanitize=address,undefined" OFF)
# The fuzz targets as libFuzzer binaries (clang only): every target compiled with coverage
# instrumentation and ASan + UBSan, for the long runs of tests/fuzz/README.md.
option(MOORFARM_FUZZ "Build tests/fuzz with libFuzzer, ASan and UBSan (clang)" OFF)
if(MOORFARM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "MOORFARM_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(MOORFARM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
set(MOORFARM_ARCH_FLAGS "")
if(MOORFARM_NATIVE)
  # For every target alike: Eigen's alignment and vector width must agree across the library,
  # the CLI and the tests.
  set(MOORFARM_ARCH_FLAGS -march=native)
  if(NOT MOORFARM_AVX512)
    list(APPEND MOORFARM_ARCH_FLAGS -mno-avx512f)
  endif()
  add_compile_options(${MOORFARM_ARCH_FLAGS})
elseif(MOORFARM_DISPATCH AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64" AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_compile_definitions(MOORFARM_DISPATCH)
  set(MOORFARM_ARCH_FLAGS "generic x86-64 with x86-64-v3 clones")
endif()
# The commit the build was configured from, for `moorfarm --version` and the result files;
# CMake configures again when HEAD moves.
set(MOORFARM_COMMIT "unknown")
find_package(Git QUIET)
if(GIT_FOUND AND EXISTS ${PROJECT_SOURCE_DIR}/.git)
  execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --short=12 HEAD WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                  OUTPUT_VARIABLE MOORFARM_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --git-path HEAD WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                  OUTPUT_VARIABLE head_file OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --symbolic-full-name HEAD WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                  OUTPUT_VARIABLE head_ref OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  foreach(f ${head_file} .git/${head_ref} .git/packed-refs)
    get_filename_component(f ${f} ABSOLUTE BASE_DIR ${PROJECT_SOURCE_DIR})
    if(EXISTS ${f})
      set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${f})
    endif()
  endforeach()
  if(NOT MOORFARM_COMMIT)
    set(MOORFARM_COMMIT "unknown")
  endif()
endif()
string(REPLACE ";" " " MOORFARM_ARCH_FLAGS "${MOORFARM_ARCH_FLAGS}")
# -Wno-maybe-uninitialized: GCC 12 false positives inside its AVX-512 headers (via Eigen).
set(MOORFARM_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wno-unused-parameter -Wno-maybe-uninitialized)
# Debug builds check bounds in the standard library and start Eigen matrices as NaN.
set(MOORFARM_DEBUG_DEFS $<$<CONFIG:Debug>:_GLIBCXX_ASSERTIONS EIGEN_INITIALIZE_MATRICES_BY_NAN>)

include(GNUInstallDirs)
add_subdirectory(src)
if(MOORFARM_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
