cmake_minimum_required(VERSION 3.16)
project(quadsmc VERSION 0.3.0 DESCRIPTION "Sliding-mode control of quadrotors, header-only" LANGUAGES CXX)

if(CMAKE_CURRENT_SOURCE_DIR STREQUAL CMAKE_SOURCE_DIR)
  set(QUADSMC_TOP_LEVEL ON)
else()
  set(QUADSMC_TOP_LEVEL OFF)
endif()

option(QUADSMC_BUILD_TESTS "Build the tests" ${QUADSMC_TOP_LEVEL})
option(QUADSMC_BUILD_APPS "Build quad_sim" ${QUADSMC_TOP_LEVEL})
option(QUADSMC_INSTALL "Generate the install rules" ${QUADSMC_TOP_LEVEL})

if(NOT TARGET Eigen3::Eigen)
  find_package(Eigen3 3.3 REQUIRED NO_MODULE)
endif()

include(GNUInstallDirs)

# The library: headers only. Users get the include path, C++17 and Eigen, nothing else
# (no warning flags, no definitions).
add_library(quadsmc INTERFACE)
add_library(quadsmc::quadsmc ALIAS quadsmc)
target_include_directories(quadsmc INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(quadsmc INTERFACE Eigen3::Eigen)
target_compile_features(quadsmc INTERFACE cxx_std_17)

# The C API (include/quadsmc/c/quadsmc.h): its one C++ source is compiled into whatever links
# quadsmc::c, with that target's compiler and flags.
add_library(quadsmc_c INTERFACE)
add_library(quadsmc::c ALIAS quadsmc_c)
target_sources(quadsmc_c INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/src/c_api/quadsmc_c.cpp>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_DATADIR}/quadsmc/c_api/quadsmc_c.cpp>)
target_link_libraries(quadsmc_c INTERFACE quadsmc)
set_target_properties(quadsmc_c PROPERTIES EXPORT_NAME c)

if(QUADSMC_TOP_LEVEL)
  if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
  endif()
  # Warnings for our own targets only; QUADSMC_WERROR=ON (CI) turns them into errors.
  option(QUADSMC_WERROR "Treat warnings as errors in quadsmc's own targets" OFF)
  # One strict list for the headers (through tests/strict_headers.cpp), the tests, the fuzz
  # targets and the apps.
  set(QUADSMC_STRICT_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wsign-conversion
      -Wold-style-cast -Wnon-virtual-dtor -Wfloat-equal -Wdouble-promotion)
  set(QUADSMC_STRICT_C_WARNINGS ${QUADSMC_STRICT_WARNINGS})
  add_library(quadsmc_warnings INTERFACE)
  # Same bits from gcc and clang at any -O: no fused multiply-add behind the code's back.
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    add_compile_options(-ffp-contract=off)
  endif()
  # QUADSMC_SANITIZE=ON (CI): the whole suite under AddressSanitizer and UndefinedBehaviorSanitizer.
  option(QUADSMC_SANITIZE "Build quadsmc's own targets with ASan and UBSan" OFF)
  if(QUADSMC_SANITIZE)
    set(sanitize -fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=all -fno-omit-frame-pointer)
    add_compile_options(${sanitize})
    add_link_options(${sanitize})
  endif()
  # QUADSMC_TSAN=ON (CI): quad_sim and its tests under ThreadSanitizer (the batch's threads).
  option(QUADSMC_TSAN "Build quadsmc's own targets with ThreadSanitizer" OFF)
  if(QUADSMC_TSAN)
    add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
    add_link_options(-fsanitize=thread)
  endif()
  # QUADSMC_FUZZ=ON (clang): libFuzzer targets in fuzz/, our code instrumented for coverage.
  option(QUADSMC_FUZZ "Build the libFuzzer targets (clang)" OFF)
  if(QUADSMC_FUZZ)
    add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all)
    add_link_options(-fsanitize=address,undefined)
  endif()
  # Instrumented builds: the batch engine's packet step is not flattened into one body (gcc took
  # over 9 minutes on it under ASan, 17 s without)
  if(QUADSMC_SANITIZE OR QUADSMC_TSAN OR QUADSMC_FUZZ)
    add_compile_definitions(QUADSMC_INSTRUMENTED=1)
  endif()
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    # C sources (the Crazyflie app's) get the list less its C++-only warnings
    list(REMOVE_ITEM QUADSMC_STRICT_C_WARNINGS -Wold-style-cast -Wnon-virtual-dtor)
    target_compile_options(quadsmc_warnings INTERFACE "$<$<COMPILE_LANGUAGE:CXX>:${QUADSMC_STRICT_WARNINGS}>"
                           "$<$<COMPILE_LANGUAGE:C>:${QUADSMC_STRICT_C_WARNINGS}>" $<$<BOOL:${QUADSMC_WERROR}>:-Werror>)
  endif()
endif()

# QUADSMC_BUILD_PYTHON=ON (pip install . sets it): the Python package's native core, which
# links quad_sim's simulator library.
option(QUADSMC_BUILD_PYTHON "Build the Python package's native module (needs nanobind)" OFF)
if(QUADSMC_BUILD_PYTHON)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  set(QUADSMC_BUILD_APPS ON)
endif()

if(QUADSMC_BUILD_APPS)
  add_subdirectory(apps)
  add_subdirectory(tools)
endif()

if(QUADSMC_BUILD_PYTHON)
  add_subdirectory(python)
endif()

if(QUADSMC_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(QUADSMC_BUILD_TESTS AND QUADSMC_BUILD_APPS)
  add_subdirectory(fuzz)
endif()

option(QUADSMC_BUILD_BENCH "Build the benchmarks (needs Google Benchmark)" ${QUADSMC_TOP_LEVEL})
if(QUADSMC_BUILD_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  else()
    message(STATUS "quadsmc: Google Benchmark not found (apt-get install libbenchmark-dev): no benchmarks")
  endif()
endif()

if(QUADSMC_INSTALL)
  include(CMakePackageConfigHelpers)
  install(DIRECTORY include/quadsmc DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(FILES src/c_api/quadsmc_c.cpp DESTINATION ${CMAKE_INSTALL_DATADIR}/quadsmc/c_api)
  install(TARGETS quadsmc quadsmc_c EXPORT quadsmcTargets)
  set(QUADSMC_CMAKE_DIR ${CMAKE_INSTALL_DATADIR}/cmake/quadsmc)
  install(EXPORT quadsmcTargets NAMESPACE quadsmc:: DESTINATION ${QUADSMC_CMAKE_DIR})
  configure_package_config_file(cmake/quadsmcConfig.cmake.in
    ${CMAKE_CURRENT_BINARY_DIR}/quadsmcConfig.cmake INSTALL_DESTINATION ${QUADSMC_CMAKE_DIR})
  write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/quadsmcConfigVersion.cmake
    COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/quadsmcConfig.cmake
    ${CMAKE_CURRENT_BINARY_DIR}/quadsmcConfigVersion.cmake DESTINATION ${QUADSMC_CMAKE_DIR})
endif()
