find_package(tomlplusplus 3 REQUIRED)

add_library(quadsmc_sim STATIC
  ../src/sim/options.cpp ../src/sim/option_table.cpp ../src/sim/observers.cpp ../src/sim/simulation.cpp
  ../src/sim/output_file.cpp ../src/sim/plot.cpp ../src/sim/batch.cpp ../src/sim/batch_output.cpp
  ../src/sim/fault_campaign.cpp ../src/sim/campaign.cpp ../src/sim/campaign_cli.cpp ../src/sim/campaign_merge.cpp)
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
