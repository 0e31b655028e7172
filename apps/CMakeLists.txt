find_package(tomlplusplus 3 REQUIRED)

add_library(quadsmc_sim STATIC
  ../src/sim/options.cpp ../src/sim/option_table.cpp ../src/sim/observers.cpp ../src/sim/simulation.cpp
  ../src/sim/output_file.cpp ../src/sim/plot.cpp ../src/sim/batch.cpp ../src/sim/batch_output.cpp
  ../src/sim/fault_campaign.cpp ../src/sim/campaign.cpp ../src/sim/campaign_cli.cpp ../src/sim/campaign_merge.cpp
  ../src/sim/flight.cpp ../src/sim/lanes_engine.cpp ../src/sim/lanes/scalar_side.cpp ../src/sim/lanes/kernel_sse2.cpp)
# The batch engine's AVX2 kernels, in a file of their own built for AVX2 without FMA (the same
# bits as the scalar code); the program picks them at run time where the processor has AVX2.
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-mavx2 QUADSMC_COMPILER_HAS_AVX2)
if(QUADSMC_COMPILER_HAS_AVX2 AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64|amd64")
  add_library(quadsmc_lanes_avx2 OBJECT ../src/sim/lanes/kernel_avx2.cpp)
  target_compile_options(quadsmc_lanes_avx2 PRIVATE -mavx2 -mno-fma -ffp-contract=off)
  target_include_directories(quadsmc_lanes_avx2 PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(quadsmc_lanes_avx2 PRIVATE quadsmc::quadsmc quadsmc_warnings)
  target_sources(quadsmc_sim PRIVATE $<TARGET_OBJECTS:quadsmc_lanes_avx2>)
  target_compile_definitions(quadsmc_sim PRIVATE QUADSMC_LANES_AVX2=1)
endif()
find_package(Threads REQUIRED)
target_include_directories(quadsmc_sim PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(quadsmc_sim PUBLIC quadsmc::quadsmc Threads::Threads PRIVATE tomlplusplus::tomlplusplus quadsmc_warnings)
target_compile_definitions(quadsmc_sim PRIVATE QUADSMC_PLOT_SCRIPTS_SOURCE="${PROJECT_SOURCE_DIR}/data/plots")

add_executable(quad_sim quad_sim.cpp)
target_link_libraries(quad_sim PRIVATE quadsmc_sim quadsmc_warnings)

add_executable(quadsmc_fault_campaign fault_campaign.cpp)
target_link_libraries(quadsmc_fault_campaign PRIVATE quadsmc_sim quadsmc_warnings)

if(QUADSMC_INSTALL)
  install(TARGETS quad_sim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/data/plots/ DESTINATION ${CMAKE_INSTALL_DATADIR}/quadsmc/plots)
endif()
