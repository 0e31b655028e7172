# Programs that attack or measure the library itself, beside quad_sim.
add_subdirectory(fault_campaign)
