# An outside project that uses an installed moorfarm: find_package(moorfarm) and the target
# moorfarm::moorfarm (tests/scripts/install_consumer.sh installs moorfarm, configures this with
# CMAKE_PREFIX_PATH at the install, builds it and runs it; the same script builds consumer.c
# with pkg-config alone).
cmake_minimum_required(VERSION 3.20)
project(moorfarm_consumer LANGUAGES CXX)
find_package(moorfarm 0.1 REQUIRED)
add_executable(consumer_cpp consumer.cpp)
target_compile_features(consumer_cpp PRIVATE cxx_std_17)
target_link_libraries(consumer_cpp PRIVATE moorfarm::moorfarm)
