# moorfarm_core: every layer in one library; the executable is a thin CLI on top.
configure_file(core/BuildConfig.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/core/BuildConfig.hpp @ONLY)
add_library(moorfarm_core
  core/BuildInfo.cpp
  core/Types.cpp
  core/Curve.cpp
  core/RigidBody.cpp
  env/Environment.cpp
  env/Waves.cpp
  env/Wind.cpp
  model/Line.cpp
  model/Platform.cpp
  model/Catenary.cpp
  model/Body.cpp
  model/Rod.cpp
  model/Cylinder.cpp
  system/System.cpp
  system/Exchange.cpp
  solve/Integrator.cpp
  solve/Accuracy.cpp
  solve/Segments.cpp
  solve/Simulation.cpp
  solve/Stability.cpp
  solve/Monitor.cpp
  io/InputLog.cpp
  io/YamlField.cpp
  io/FarmReader.cpp
  io/ResultWriter.cpp
  io/MoorDynDeck.cpp
  parallel/Partition.cpp
  parallel/MpiExchange.cpp
  batch/Job.cpp
  batch/CaseSummary.cpp
  batch/Statistics.cpp
  batch/BatchFile.cpp
  app/FarmRun.cpp
  app/Batch.cpp
  app/Commands.cpp
  app/Generate.cpp
  app/Coupling.cpp
  app/moorfarm_c.cpp
)
target_include_directories(moorfarm_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(moorfarm_core PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(moorfarm_core PUBLIC Eigen3::Eigen MPI::MPI_CXX HDF5::HDF5 yaml-cpp::yaml-cpp)
target_compile_options(moorfarm_core PRIVATE ${MOORFARM_WARNINGS} ${MOORFARM_OPT})
target_compile_definitions(moorfarm_core PUBLIC ${MOORFARM_DEBUG_DEFS})

add_executable(moorfarm app/main.cpp)
target_link_libraries(moorfarm PRIVATE moorfarm_core)
if(TARGET CLI11::CLI11)
  target_link_libraries(moorfarm PRIVATE CLI11::CLI11)
endif()
target_compile_options(moorfarm PRIVATE ${MOORFARM_WARNINGS})

# A coupled code in miniature, in C, through app/moorfarm_c.h.
add_executable(moorfarm_coupling_example app/coupling_example.c)
target_link_libraries(moorfarm_coupling_example PRIVATE moorfarm_core m)

# The wave sums over components (env/Waves.cpp) vectorise sin, cos and exp only with
# -ffast-math; it is confined to that file, whose results are the same on every rank of a run
# (the file holds no NaN or infinity logic). Measured in README "Performance" (waves).
# -Wno-psabi: its block vectors are passed between inline helpers only, never across an ABI.
set_source_files_properties(env/Waves.cpp PROPERTIES COMPILE_OPTIONS "-ffast-math;-Wno-psabi")
