# A project outside quadsmc that uses it, either installed (find_package) or as a
# subdirectory (-DQUADSMC_SOURCE_DIR=...). tests/ builds it both ways.
cmake_minimum_required(VERSION 3.16)
project(quadsmc_consumer LANGUAGES C CXX)

if(QUADSMC_SOURCE_DIR)
  add_subdirectory(${QUADSMC_SOURCE_DIR} quadsmc)
else()
  find_package(quadsmc 0.3 CONFIG REQUIRED)
endif()

add_executable(hover_check main.cpp)
target_link_libraries(hover_check PRIVATE quadsmc::quadsmc)

# The C API: quadsmc::c compiles its C++ source into this program.
add_executable(hover_c hover_c.c)
target_link_libraries(hover_c PRIVATE quadsmc::c)
