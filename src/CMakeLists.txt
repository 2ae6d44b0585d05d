# moorfarm_core: every layer in one library; the executable is a thin CLI on top.
configure_file(core/BuildConfig.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/core/BuildConfig.hpp @ONLY)
add_library(moorfarm_core
  core/BuildInfo.cpp
  core/Types.cpp
  core/Curve.cpp
  core/RigidBody.cpp
  env/Environment.cpp
  env/Bathymetry.cpp
  env/CurrentField.cpp
  env/Waves.cpp
  env/WaveCache.cpp
  env/Wind.cpp
  model/Line.cpp
  model/LineModes.cpp
  model/Syrope.cpp
  model/Platform.cpp
  model/Catenary.cpp
  model/Body.cpp
  model/Rod.cpp
  model/Cylinder.cpp
  system/System.cpp
  system/SystemLoads.cpp
  system/SystemFailures.cpp
  system/SystemModes.cpp
  system/Exchange.cpp
  solve/Integrator.cpp
  solve/Accuracy.cpp
  solve/Segments.cpp
  solve/Simulation.cpp
  solve/Stability.cpp
  solve/Monitor.cpp
  io/InputLog.cpp
  io/YamlField.cpp
  io/Keys.cpp
  io/KeyTable.cpp
  io/KeyTableObjects.cpp
  io/FarmReader.cpp
  io/FarmEnvironment.cpp
  io/FarmObjects.cpp
  io/FarmBuilder.cpp
  io/FarmPlacement.cpp
  io/ResultWriter.cpp
  io/Xdmf.cpp
  io/MoorDynDeck.cpp
  io/MoorDynDeckSections.cpp
  io/MoorDynDeckWater.cpp
  io/MoorDynDeckYaml.cpp
  parallel/Partition.cpp
  parallel/MpiExchange.cpp
  parallel/WorkQueue.cpp
  batch/Job.cpp
  batch/CaseSummary.cpp
  batch/Statistics.cpp
  batch/BatchFile.cpp
  app/FarmRun.cpp
  app/Batch.cpp
  app/Commands.cpp
  app/Generate.cpp
  app/Coupling.cpp
)
target_include_directories(moorfarm_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(moorfarm_core PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(moorfarm_core PUBLIC Eigen3::Eigen MPI::MPI_CXX HDF5::HDF5 yaml-cpp::yaml-cpp)
target_compile_options(moorfarm_core PRIVATE ${MOORFARM_WARNINGS} ${MOORFARM_OPT})
target_compile_definitions(moorfarm_core PUBLIC ${MOORFARM_DEBUG_DEFS})
# Position independent, so the shared library below can hold it; -fno-semantic-interposition
# keeps GCC inlining and calling its functions directly, as in a non-PIC build (measured in
# src/api/README.md, "Install and link").
set_target_properties(moorfarm_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(moorfarm_core PRIVATE -fno-semantic-interposition)

# libmoorfarm.so: the C coupling interface (api/moorfarm/moorfarm_c.h) and its header-only
# C++ wrapper (api/moorfarm/moorfarm.hpp) over the whole engine, which stays inside: only the
# moorfarm_* functions are exported, so a host sees none of moorfarm's internals or of the
# static pieces they are built from.
add_library(moorfarm_shared SHARED app/moorfarm_c.cpp)
add_library(moorfarm::moorfarm ALIAS moorfarm_shared)
set_target_properties(moorfarm_shared PROPERTIES OUTPUT_NAME moorfarm EXPORT_NAME moorfarm
                      CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
                      VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
target_include_directories(moorfarm_shared PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/api>
                                                  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(moorfarm_shared PRIVATE moorfarm_core)
target_link_options(moorfarm_shared PRIVATE -Wl,--exclude-libs,ALL -Wl,--no-undefined)
target_compile_options(moorfarm_shared PRIVATE ${MOORFARM_WARNINGS})

add_executable(moorfarm app/main.cpp)
target_link_libraries(moorfarm PRIVATE moorfarm_core)
if(TARGET CLI11::CLI11)
  target_link_libraries(moorfarm PRIVATE CLI11::CLI11)
endif()
target_compile_options(moorfarm PRIVATE ${MOORFARM_WARNINGS})

# A coupled code in miniature, in C, through the shared library's moorfarm/moorfarm_c.h.
add_executable(moorfarm_coupling_example app/coupling_example.c)
target_link_libraries(moorfarm_coupling_example PRIVATE moorfarm::moorfarm m)

# A coupled code across ranks (moorfarm_create_on): every rank the same poses, the farm split by
# mooring cluster, every platform's loads on every rank.
add_executable(moorfarm_coupling_mpi_example app/coupling_mpi_example.c)
target_link_libraries(moorfarm_coupling_mpi_example PRIVATE moorfarm::moorfarm MPI::MPI_C m)

# The same in Fortran, through the module over the C interface (api/moorfarm/moorfarm.f90).
if(MOORFARM_FORTRAN)
  add_executable(moorfarm_coupling_example_f api/moorfarm/moorfarm.f90 app/coupling_example.f90)
  set_target_properties(moorfarm_coupling_example_f PROPERTIES Fortran_MODULE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/fortran)
  target_link_libraries(moorfarm_coupling_example_f PRIVATE moorfarm::moorfarm)
endif()

# The wave sums over components (env/Waves.cpp) vectorise sin, cos and exp only with
# -ffast-math; it is confined to the waves' two files, Waves.cpp and its caches' interpolation
# (env/WaveCache.cpp, split from it: the same options, or its results change), whose results
# are the same on every rank of a run (they hold no NaN or infinity logic). Measured in
# tests/README.md, "Waves".
# -Wno-psabi: their block vectors are passed between inline helpers only, never across an ABI.
set_source_files_properties(env/Waves.cpp env/WaveCache.cpp PROPERTIES COMPILE_OPTIONS "-ffast-math;-Wno-psabi")

# cmake --install: the program, the shared library, its two public headers, the CMake package
# (moorfarmConfig.cmake, target moorfarm::moorfarm) and moorfarm.pc. tests/install/ builds an
# outside project against the installed tree both ways.
include(CMakePackageConfigHelpers)
install(TARGETS moorfarm RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS moorfarm_shared EXPORT moorfarmTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES api/moorfarm/moorfarm_c.h api/moorfarm/moorfarm.hpp api/moorfarm/moorfarm.f90 DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/moorfarm)
install(EXPORT moorfarmTargets NAMESPACE moorfarm:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/moorfarm)
configure_package_config_file(cmake/moorfarmConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/moorfarmConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/moorfarm)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/moorfarmConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/moorfarmConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/moorfarmConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/moorfarm)
configure_file(cmake/moorfarm.pc.in ${CMAKE_CURRENT_BINARY_DIR}/moorfarm.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/moorfarm.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

# The Python package moorfarm: its pure-Python part (python/moorfarm/*.py) and the engine as the
# extension moorfarm._core, laid out in build/python/moorfarm so that PYTHONPATH=build/python
# imports it from the build tree; installed into PREFIX/lib/python3.X/dist-packages (on
# Debian's path for the prefix /usr/local, where .ci/setup installs it).
if(MOORFARM_PYTHON)
  pybind11_add_module(moorfarm_python MODULE NO_EXTRAS python/module.cpp)
  set_target_properties(moorfarm_python PROPERTIES OUTPUT_NAME _core
                        LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python/moorfarm)
  target_link_libraries(moorfarm_python PRIVATE moorfarm_core)
  target_link_options(moorfarm_python PRIVATE -Wl,--exclude-libs,ALL)
  target_compile_options(moorfarm_python PRIVATE ${MOORFARM_WARNINGS})
  target_include_directories(moorfarm_python PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
  set(MOORFARM_PYTHON_SOURCES python/moorfarm/__init__.py python/moorfarm/results.py)
  foreach(f ${MOORFARM_PYTHON_SOURCES})
    get_filename_component(name ${f} NAME)
    configure_file(${f} ${PROJECT_BINARY_DIR}/python/moorfarm/${name} COPYONLY)
  endforeach()
  set(MOORFARM_PYTHON_DIR "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages"
      CACHE STRING "where the Python package is installed, relative to the prefix")
  install(TARGETS moorfarm_python LIBRARY DESTINATION ${MOORFARM_PYTHON_DIR}/moorfarm)
  install(FILES ${MOORFARM_PYTHON_SOURCES} DESTINATION ${MOORFARM_PYTHON_DIR}/moorfarm)
endif()
