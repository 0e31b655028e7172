find_package(tomlplusplus 3 REQUIRED)

# quad_sim's rooms (apps/quad_sim/README.md): io <- scenario <- flight <- engine <- {batch,
# campaign, compare} <- cli. Everything but cli/ is the library quadsmc_sim, which the tests, the fuzz
# targets, the Python package and the benchmark link too.
set(quad_sim_dir ${CMAKE_CURRENT_SOURCE_DIR}/quad_sim)
add_library(quadsmc_sim STATIC
  quad_sim/io/arguments.cpp quad_sim/io/text.cpp quad_sim/io/output_file.cpp quad_sim/io/plot.cpp quad_sim/io/animation.cpp
  quad_sim/scenario/options.cpp quad_sim/scenario/option_table.cpp quad_sim/scenario/checks.cpp
  quad_sim/flight/observers.cpp quad_sim/flight/simulation.cpp quad_sim/flight/flight.cpp
  quad_sim/engine/lanes_engine.cpp quad_sim/engine/lanes/scalar_side.cpp quad_sim/engine/lanes/kernel_sse2.cpp
  quad_sim/batch/batch.cpp quad_sim/batch/batch_output.cpp
  quad_sim/campaign/campaign.cpp quad_sim/campaign/statistics.cpp quad_sim/campaign/merge.cpp
  quad_sim/cli/fly_command.cpp quad_sim/cli/flight_output.cpp quad_sim/cli/row_stream.cpp quad_sim/cli/campaign_command.cpp
  quad_sim/compare/compare.cpp quad_sim/cli/merge_command.cpp quad_sim/cli/compare_command.cpp)
# The batch engine's AVX2 kernels, in a file of their own built for AVX2 without FMA (the same
# bits as the scalar code); the program picks them at run time where the processor has AVX2.
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-mavx2 QUADSMC_COMPILER_HAS_AVX2)
if(QUADSMC_COMPILER_HAS_AVX2 AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64|amd64")
  add_library(quadsmc_lanes_avx2 OBJECT quad_sim/engine/lanes/kernel_avx2.cpp)
  target_compile_options(quadsmc_lanes_avx2 PRIVATE -mavx2 -mno-fma -ffp-contract=off)
  target_include_directories(quadsmc_lanes_avx2 PRIVATE ${quad_sim_dir})
  target_link_libraries(quadsmc_lanes_avx2 PRIVATE quadsmc::quadsmc quadsmc_warnings)
  target_sources(quadsmc_sim PRIVATE $<TARGET_OBJECTS:quadsmc_lanes_avx2>)
  target_compile_definitions(quadsmc_sim PRIVATE QUADSMC_LANES_AVX2=1)
endif()
find_package(Threads REQUIRED)
target_include_directories(quadsmc_sim PUBLIC ${quad_sim_dir})
target_link_libraries(quadsmc_sim PUBLIC quadsmc::quadsmc Threads::Threads PRIVATE tomlplusplus::tomlplusplus quadsmc_warnings)
target_compile_definitions(quadsmc_sim PRIVATE QUADSMC_PLOT_SCRIPTS_SOURCE="${PROJECT_SOURCE_DIR}/data/plots")

add_executable(quad_sim quad_sim/cli/main.cpp)
target_link_libraries(quad_sim PRIVATE quadsmc_sim quadsmc_warnings)


if(QUADSMC_INSTALL)
  install(TARGETS quad_sim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/data/plots/ DESTINATION ${CMAKE_INSTALL_DATADIR}/quadsmc/plots)
endif()
