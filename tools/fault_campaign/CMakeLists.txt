# quadsmc_fault_campaign: seeded random scenarios that attack the controller (fault_campaign.hpp).
# It links quadsmc_sim for its number parsing only.
add_executable(quadsmc_fault_campaign main.cpp fault_campaign.cpp)
target_link_libraries(quadsmc_fault_campaign PRIVATE quadsmc_sim quadsmc_warnings)
