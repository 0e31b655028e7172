find_package(Catch2 2.13 REQUIRED)
include(Catch)

add_library(quadsmc_test_main OBJECT main.cpp)
target_link_libraries(quadsmc_test_main PUBLIC Catch2::Catch2)

add_executable(quadsmc_tests
  test_rk4.cpp test_dynamics.cpp test_rotors.cpp test_smc.cpp test_closed_loop.cpp)
target_link_libraries(quadsmc_tests PRIVATE quadsmc::quadsmc quadsmc_test_warnings quadsmc_test_main)
catch_discover_tests(quadsmc_tests)

# Its own executable: it replaces the global operator new.
add_executable(quadsmc_no_alloc_tests test_no_alloc.cpp)
target_link_libraries(quadsmc_no_alloc_tests PRIVATE quadsmc::quadsmc quadsmc_test_warnings quadsmc_test_main)
catch_discover_tests(quadsmc_no_alloc_tests)

# The float core must compile without promoting to double, warnings as errors.
# Every header, with the full warning list as errors (whatever QUADSMC_WERROR says).
add_library(quadsmc_float_core OBJECT float_core.cpp strict_headers.cpp)
target_link_libraries(quadsmc_float_core PRIVATE quadsmc::quadsmc)
target_compile_options(quadsmc_float_core PRIVATE ${QUADSMC_STRICT_WARNINGS} -Werror)
add_test(NAME float_core_compiles_without_double_promotion
  COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target quadsmc_float_core)

# The version in config.hpp is the project's version.
add_test(NAME version_header_matches_project
  COMMAND ${CMAKE_COMMAND} -DHEADER=${PROJECT_SOURCE_DIR}/include/quadsmc/config.hpp
          -DVERSION=${PROJECT_VERSION} -P ${CMAKE_CURRENT_SOURCE_DIR}/version_test.cmake)

add_test(NAME package_find_package_and_add_subdirectory
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DWORK_DIR=${CMAKE_BINARY_DIR}/package_test -DGENERATOR=${CMAKE_GENERATOR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/package_test.cmake)
set_tests_properties(package_find_package_and_add_subdirectory PROPERTIES TIMEOUT 600)
