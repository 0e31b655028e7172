find_package(Catch2 2.13 REQUIRED)
include(Catch)

add_library(quadsmc_test_main OBJECT main.cpp)
# A test name that ctest cannot pass back to Catch (a ';' splits it) would match no test case
# and pass having run nothing: that is a failure.
set(QUADSMC_CATCH_PROPERTIES FAIL_REGULAR_EXPRESSION "No tests ran|No test cases matched")
target_link_libraries(quadsmc_test_main PUBLIC Catch2::Catch2)
target_include_directories(quadsmc_test_main PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})  # support.hpp, from any folder

# The library's tests, one folder per layer of include/quadsmc and a file per header or topic.
add_executable(quadsmc_tests
  core/test_trig.cpp
  model/test_dynamics.cpp model/test_rotors.cpp model/test_estimator_state.cpp model/test_airframe_layout.cpp
  model/test_independent_plant.cpp
  control/test_config.cpp control/test_smc.cpp control/test_command_filter.cpp control/test_reference_model.cpp
  control/test_any_quadrotor.cpp control/test_super_twisting.cpp control/test_geometric.cpp control/test_pid.cpp
  sim/test_rk4.cpp sim/test_loop.cpp sim/test_trajectory.cpp sim/test_closed_loop.cpp sim/test_tracking_error.cpp
  bench/test_bench_reference.cpp)
target_link_libraries(quadsmc_tests PRIVATE quadsmc::quadsmc quadsmc_warnings quadsmc_test_main)
target_include_directories(quadsmc_tests PRIVATE ${PROJECT_SOURCE_DIR}/bench)  # the benchmark's yardsticks
catch_discover_tests(quadsmc_tests PROPERTIES ${QUADSMC_CATCH_PROPERTIES})

# The C API compiled once for the tests that link it (quadsmc::c compiles it in each consumer,
# with the consumer's flags; the package test checks that way of using it).
add_library(quadsmc_c_tested STATIC ${PROJECT_SOURCE_DIR}/src/c_api/quadsmc_c.cpp)
target_link_libraries(quadsmc_c_tested PUBLIC quadsmc::quadsmc PRIVATE quadsmc_warnings)

# The C API from C: a C99 program (strict, warnings as errors) flies the closed loop through it
# and compares every output with the C++ API's (reference.cpp).
enable_language(C)
add_executable(quadsmc_c_api_test c_api/c_api_test.c c_api/reference.cpp)
target_link_libraries(quadsmc_c_api_test PRIVATE quadsmc_c_tested m)
set_source_files_properties(c_api/c_api_test.c PROPERTIES COMPILE_OPTIONS "-std=c99;-Wall;-Wextra;-pedantic;-Werror")
set_source_files_properties(c_api/reference.cpp PROPERTIES COMPILE_OPTIONS "${QUADSMC_STRICT_WARNINGS};-Werror")
target_compile_options(quadsmc_c_api_test PRIVATE $<$<COMPILE_LANGUAGE:CXX>:${QUADSMC_STRICT_WARNINGS};-Werror>)
add_test(NAME c_api_from_c99_bit_identical_to_cpp COMMAND quadsmc_c_api_test)
# The header alone is C99 and C11, with every warning an error.
foreach(standard c99 c11)
  add_test(NAME c_api_header_alone_${standard}
    COMMAND ${CMAKE_C_COMPILER} -std=${standard} -Wall -Wextra -pedantic -Werror -fsyntax-only -x c
            ${PROJECT_SOURCE_DIR}/include/quadsmc/c/quadsmc.h)
endforeach()
# The storage contract: aligned storage works, misaligned storage is refused by every call and
# never written; the size, alignment and ABI queries match the header. As C99 and as C++.
add_executable(quadsmc_c_api_storage_c c_api/c_api_storage.c)
target_link_libraries(quadsmc_c_api_storage_c PRIVATE quadsmc_c_tested)
set_source_files_properties(c_api/c_api_storage.c PROPERTIES COMPILE_OPTIONS "-std=c99;-Wall;-Wextra;-pedantic;-Werror")
add_test(NAME c_api_storage_alignment_from_c99 COMMAND quadsmc_c_api_storage_c)
add_executable(quadsmc_c_api_storage_cpp c_api/c_api_storage.cpp)
target_link_libraries(quadsmc_c_api_storage_cpp PRIVATE quadsmc_c_tested)
target_compile_options(quadsmc_c_api_storage_cpp PRIVATE -Wall -Wextra -Werror)
add_test(NAME c_api_storage_alignment_from_cpp COMMAND quadsmc_c_api_storage_cpp)
# A firmware that flies one controller builds the C API with QUADSMC_C_CONTROLLERS: the
# sliding-mode controller alone refuses the baselines' inits and flies.
add_library(quadsmc_c_sliding_mode_only STATIC ${PROJECT_SOURCE_DIR}/src/c_api/quadsmc_c.cpp)
target_link_libraries(quadsmc_c_sliding_mode_only PUBLIC quadsmc::quadsmc PRIVATE quadsmc_warnings)
target_compile_definitions(quadsmc_c_sliding_mode_only PRIVATE QUADSMC_C_CONTROLLERS=1u)
add_executable(quadsmc_c_api_subset c_api/c_api_subset.c)
target_link_libraries(quadsmc_c_api_subset PRIVATE quadsmc_c_sliding_mode_only)
set_source_files_properties(c_api/c_api_subset.c PROPERTIES COMPILE_OPTIONS "-std=c99;-Wall;-Wextra;-pedantic;-Werror")
add_test(NAME c_api_without_the_baselines_refuses_them COMMAND quadsmc_c_api_subset)

# The Crazyflie app's conversion header and its logic flown in the loop, on the host (no firmware
# sources needed).
add_executable(quadsmc_crazyflie_tests crazyflie/test_crazyflie_conversion.cpp crazyflie/test_crazyflie_app.cpp
               ${PROJECT_SOURCE_DIR}/examples/crazyflie/src/quadsmc_app.c)
target_link_libraries(quadsmc_crazyflie_tests PRIVATE quadsmc_c_tested quadsmc_warnings quadsmc_test_main)
target_include_directories(quadsmc_crazyflie_tests PRIVATE ${PROJECT_SOURCE_DIR}/examples/crazyflie/src)
catch_discover_tests(quadsmc_crazyflie_tests PROPERTIES ${QUADSMC_CATCH_PROPERTIES})
set_tests_properties(c_api_from_c99_bit_identical_to_cpp PROPERTIES PASS_REGULAR_EXPRESSION "passed: 0 failures")

# Its own executable: it replaces the global operator new.
add_executable(quadsmc_no_alloc_tests control/test_no_alloc.cpp)
target_link_libraries(quadsmc_no_alloc_tests PRIVATE quadsmc::quadsmc quadsmc_warnings quadsmc_test_main)
# Under ASan, memory from before main comes from the runtime's own operator new and reaches our
# delete (free): a pairing ASan cannot see through, not a bug. Our new and delete agree.
catch_discover_tests(quadsmc_no_alloc_tests PROPERTIES ENVIRONMENT "ASAN_OPTIONS=alloc_dealloc_mismatch=0"
                     ${QUADSMC_CATCH_PROPERTIES})

# The float core must compile without promoting to double, warnings as errors.
# Every header, with the full warning list as errors (whatever QUADSMC_WERROR says).
add_library(quadsmc_float_core OBJECT float_core.cpp strict_headers.cpp)
target_link_libraries(quadsmc_float_core PRIVATE quadsmc::quadsmc)
target_compile_options(quadsmc_float_core PRIVATE ${QUADSMC_STRICT_WARNINGS} -Werror)
add_test(NAME float_core_compiles_without_double_promotion
  COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target quadsmc_float_core)

# The headers refuse fast-math (it deletes the NaN guards). The flag is spelt in two pieces so
# that a search of the tree for it finds only real uses.
string(CONCAT fast_math_flag "-f" "fast-math")
add_test(NAME headers_refuse_fast_math
  COMMAND ${CMAKE_CXX_COMPILER} -std=c++17 ${fast_math_flag} -fsyntax-only -I${PROJECT_SOURCE_DIR}/include
          -isystem ${EIGEN3_INCLUDE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/fast_math_refused.cpp)
set_tests_properties(headers_refuse_fast_math PROPERTIES
  PASS_REGULAR_EXPRESSION "quadsmc must not be compiled with fast-math")

# The include tree is the layer diagram, and the firmware part pulls in no stream or stdio.
add_test(NAME headers_stay_in_their_layers
  COMMAND ${CMAKE_COMMAND} -DCXX=${CMAKE_CXX_COMPILER} -DINCLUDE_DIR=${PROJECT_SOURCE_DIR}/include
          -DEIGEN_DIR=${EIGEN3_INCLUDE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/layers_test.cmake)

# quad_sim's rooms are its layer diagram too (apps/quad_sim/README.md).
add_test(NAME program_stays_in_its_rooms
  COMMAND ${CMAKE_COMMAND} -DPROGRAM_DIR=${PROJECT_SOURCE_DIR}/apps/quad_sim -DTOOLS_DIR=${PROJECT_SOURCE_DIR}/tools
          -P ${CMAKE_CURRENT_SOURCE_DIR}/program_layers_test.cmake)

# The version in core/version.hpp is the project's version.
add_test(NAME version_header_matches_project
  COMMAND ${CMAKE_COMMAND} -DHEADER=${PROJECT_SOURCE_DIR}/include/quadsmc/core/version.hpp
          -DVERSION=${PROJECT_VERSION} -P ${CMAKE_CURRENT_SOURCE_DIR}/version_test.cmake)

add_test(NAME package_find_package_and_add_subdirectory
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DWORK_DIR=${CMAKE_BINARY_DIR}/package_test -DGENERATOR=${CMAKE_GENERATOR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/package_test.cmake)
set_tests_properties(package_find_package_and_add_subdirectory PROPERTIES TIMEOUT 600)

if(TARGET quad_sim)
  add_executable(quadsmc_sim_tests quad_sim/test_sim.cpp quad_sim/test_lanes.cpp quad_sim/test_statistics.cpp quad_sim/test_arguments.cpp
                                   quad_sim/test_text.cpp)
  target_link_libraries(quadsmc_sim_tests PRIVATE quadsmc_sim quadsmc_warnings quadsmc_test_main)
  target_compile_definitions(quadsmc_sim_tests PRIVATE QUAD_SIM_EXE="$<TARGET_FILE:quad_sim>")
  add_dependencies(quadsmc_sim_tests quad_sim)
  catch_discover_tests(quadsmc_sim_tests WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} PROPERTIES ${QUADSMC_CATCH_PROPERTIES})

  # quad_sim as a user meets it: exit codes, messages, and the files left behind.
  set(cli_work ${CMAKE_CURRENT_BINARY_DIR}/cli)
  function(quad_sim_case name rc args)
    cmake_parse_arguments(C "" "STDERR;STDOUT;ABSENT;PRESENT;CONFIG_TEXT;LAST_LINE;LAST_LINE_FILE;ENV" "" ${ARGN})
    set(defs -DEXE=$<TARGET_FILE:quad_sim> -DWORK=${cli_work}/${name} -DRC=${rc} "-DARGS=${args}")
    foreach(key STDERR STDOUT ABSENT PRESENT CONFIG_TEXT LAST_LINE LAST_LINE_FILE ENV)
      if(DEFINED C_${key})
        list(APPEND defs "-D${key}=${C_${key}}")
      endif()
    endforeach()
    add_test(NAME quad_sim_${name} COMMAND ${CMAKE_COMMAND} ${defs} -P ${CMAKE_CURRENT_SOURCE_DIR}/quad_sim/cli_case.cmake)
  endfunction()

  # every preset's figures, drawn without a gnuplot warning (the rotor panel fits the rotor model)
  foreach(plot_case "paper|--traj|circle" "paper_ideal_rotors|--rotors|ideal" "crazyflie|--vehicle|crazyflie|--design-gains"
                    "hummingbird|--vehicle|hummingbird|--design-gains|--traj|step")
    string(REPLACE "|" ";" plot_args "${plot_case}")
    list(POP_FRONT plot_args plot_name)
    string(REPLACE ";" "|" plot_args "${plot_args}")
    add_test(NAME quad_sim_plot_${plot_name}
      COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:quad_sim> -DWORK=${cli_work}/plot_${plot_name}
              "-DARGS=${plot_args}|--duration|3" -P ${CMAKE_CURRENT_SOURCE_DIR}/quad_sim/plot_case.cmake)
    set_tests_properties(quad_sim_plot_${plot_name} PROPERTIES SKIP_REGULAR_EXPRESSION "SKIPPED:")
  endforeach()
  # the animated GIF: its frame count from its own blocks, its delays, no temporaries, a failure leaves none
  find_program(QUADSMC_TEST_PYTHON3 python3 REQUIRED)
  add_test(NAME quad_sim_animate
    COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:quad_sim> -DWORK=${cli_work}/animate -DPYTHON=${QUADSMC_TEST_PYTHON3}
            -DCOUNTER=${CMAKE_CURRENT_SOURCE_DIR}/quad_sim/gif_frames.py -P ${CMAKE_CURRENT_SOURCE_DIR}/quad_sim/animate_case.cmake)
  set_tests_properties(quad_sim_animate PROPERTIES SKIP_REGULAR_EXPRESSION "SKIPPED:")

  quad_sim_case(default_circle 0 "--traj|circle" STDERR "position error.*RMS" PRESENT quad_sim_circle.csv
                LAST_LINE "^# complete: 20001 rows$" LAST_LINE_FILE quad_sim_circle.csv)
  quad_sim_case(help 0 "--help" STDOUT "--dt NUM.*physics step.*default 0.001")
  quad_sim_case(version 0 "--version" STDOUT "quad_sim ${PROJECT_VERSION}")
  quad_sim_case(stdout_output 0 "--duration|0.01|--out|-" STDOUT "t,x,y,z,vx.*# complete: 11 rows")
  quad_sim_case(no_output 0 "--no-output|--duration|6" STDERR "position error \\(t >= 5 s\\): RMS" ABSENT quad_sim_circle.csv)
  # a flight shorter than the settle time has no error figure, and must not print 0 as one
  quad_sim_case(no_error_window 0 "--no-output|--duration|1" STDERR "position and yaw error: none measured, the flight ends before --settle-time 5 s")
  quad_sim_case(batch_no_error_window 0 "--batch|4|--duration|1|--no-output"
                STDERR "position error: none measured, the flights end before --settle-time 5 s")
  quad_sim_case(log_every 0 "--duration|1|--log-every|10|--out|sparse.csv"
                LAST_LINE "^# complete: 101 rows$" LAST_LINE_FILE sparse.csv)
  quad_sim_case(unknown_trajectory 2 "--traj|square"
                STDERR "--traj: expected one of hover, step, circle, helix, figure8, waypoints, got 'square'")
  quad_sim_case(unknown_option 2 "--frobnicate|3" STDERR "--frobnicate: unknown option")
  quad_sim_case(stray_argument 2 "circle" STDERR "unexpected argument 'circle'")
  quad_sim_case(missing_value 2 "--dt" STDERR "--dt: missing value")
  quad_sim_case(not_a_number 2 "--dt|abc" STDERR "--dt: expected a number in \\[1e-09, 0.1\\] s, got 'abc'")
  quad_sim_case(nan 2 "--radius|nan" STDERR "--radius: expected a number in \\(0, 1000\\] m, got 'nan'")
  quad_sim_case(infinity 2 "--duration|inf" STDERR "--duration: expected a number")
  quad_sim_case(trailing_garbage 2 "--dt=0.001s" STDERR "--dt: expected a number in .*got '0.001s'")
  quad_sim_case(out_of_range 2 "--dt|0.5" STDERR "--dt: expected a number in \\[1e-09, 0.1\\] s, got 0.5")
  quad_sim_case(denormal_dt 2 "--dt|4.9e-324" STDERR "--dt: expected a number in \\[1e-09, 0.1\\] s, got 4.9e-324")
  # resource budgets, each named in its message
  quad_sim_case(too_many_steps 2 "--duration|1e6|--dt|1e-9|--no-output"
                STDERR "--max-steps: the run needs 1e\\+15 physics steps .*raise --max-steps")
  quad_sim_case(too_much_output 2 "--duration|1e5|--out|big.csv"
                STDERR "--max-output: the CSV could reach [0-9]+ bytes .*more than --max-output 2000000000")
  quad_sim_case(batch_too_many_steps 2 "--batch|100000|--duration|20|--no-output"
                STDERR "--max-steps: .*times --batch 100000")
  quad_sim_case(budget_raised 0 "--duration|2|--max-steps|2000|--max-output|2000000|--out|o.csv"
                LAST_LINE "^# complete: 2001 rows$" LAST_LINE_FILE o.csv)
  # one policy for repeated options: refused, --config's keys overridden by the command line
  quad_sim_case(repeated_option 2 "--dt|0.001|--dt|0.002" STDERR "--dt: given twice")
  quad_sim_case(repeated_out 2 "--out|a.csv|--out|b.csv" STDERR "--out: given twice" ABSENT "a.csv|b.csv")
  quad_sim_case(out_equals 0 "--duration|0.01|--out=a.csv" PRESENT "a.csv")
  # the vehicle preset is applied first wherever it stands: the vehicle's fields override it
  quad_sim_case(preset_after_field 0 "--mass|0.04|--vehicle|crazyflie|--duration|0.01|--out|-" STDOUT "# mass = 0.04\n")
  # the ranges --help prints are the library's, and messages name the option
  quad_sim_case(library_range 2 "--boundary-layer|1e-7,1,1,1,1,1"
                STDERR "--boundary-layer: expected a number in \\[1e-06, 10000\\] m/s \\| rad/s, got 1e-7")
  quad_sim_case(help_library_range 0 "--help" STDOUT "boundary layer half-widths Phi_1..6, each in \\[1e-06, 10000\\]")
  quad_sim_case(long_value_cut 2 "--radius|99999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999x"
                STDERR "got '9+\\.\\.\\.' \\(93 characters\\)")
  quad_sim_case(negative_mass 2 "--mass|-1" STDERR "--mass: expected a number in \\(0, ")
  quad_sim_case(bad_vector 2 "--center|1,2" STDERR "--center: expected 3 comma-separated numbers")
  quad_sim_case(bad_seed 2 "--seed|-4" STDERR "--seed: expected a whole number in \\[0, 18446744073709551615\\], got '-4'")
  quad_sim_case(bad_log_every 2 "--log-every|2.5" STDERR "--log-every: expected a whole number")
  quad_sim_case(control_rate_not_multiple 2 "--control-rate|300"
                STDERR "--control-rate: the physics rate 1/dt = 1000 Hz must be a whole multiple of the control rate 300 Hz")
  quad_sim_case(control_rate_above_physics 2 "--control-rate|2000" STDERR "--control-rate: the physics rate")
  quad_sim_case(duration_not_whole_steps 2 "--duration|1.0005" STDERR "--duration: 1.0005 s is not a whole number of --dt steps")
  quad_sim_case(cannot_lift 2 "--mass|5" STDERR "vehicle parameters: rotors cannot lift the vehicle")
  quad_sim_case(inertia_triangle 2 "--inertia|0.001,0.001,0.01" STDERR "vehicle parameters: inertia violates the triangle inequality .* by more than 5 %")
  # a measured inertia 1 % off the triangle inequality (as the Crazyflie 2.0's) flies, with a warning
  quad_sim_case(inertia_measured 0 "--inertia|0.0054,0.0054,0.0109|--duration|1|--no-output"
                STDERR "warning: vehicle: inertia violates the triangle inequality by less than 5 %")
  quad_sim_case(plant_mismatch_not_physical 2 "--mass-error|10" STDERR "--mass-error/--inertia-error: .*cannot lift")
  quad_sim_case(unwritable_output 2 "--out|/nonexistent/dir/run.csv" STDERR "--out: cannot write /nonexistent/dir/run.csv")
  quad_sim_case(plot_needs_file 2 "--out|-|--plot|figs" STDERR "--plot: needs a CSV file")
  quad_sim_case(animate_needs_file 2 "--no-output|--animate|a.gif" STDERR "--animate: needs a CSV file")
  quad_sim_case(animate_one_flight 2 "--batch|3|--animate|a.gif" STDERR "--animate: not with --batch")
  quad_sim_case(animate_not_the_csv 2 "--out|run.csv|--animate|run.csv" STDERR "--animate: run.csv is the CSV file")
  quad_sim_case(animate_speed_range 2 "--animate|a.gif|--animate-speed|0" STDERR "--animate-speed: .*\\(0, 1000\\]")
  quad_sim_case(config_missing 2 "--config|missing.toml" STDERR "--config: cannot read missing.toml: No such file")
  quad_sim_case(config_malformed 2 "--config|config.toml" CONFIG_TEXT "[scenario]\ndt = 0.001\nduration = = 3\n"
                STDERR "--config: config.toml:3:")
  quad_sim_case(config_unknown_key 2 "--config|config.toml" CONFIG_TEXT "[scenario]\n\nspeed = 3\n"
                STDERR "--config: config.toml:3:9: scenario.speed: unknown key")
  quad_sim_case(config_out_of_range 2 "--config|config.toml" CONFIG_TEXT "[vehicle]\nmass = -0.5\n"
                STDERR "--config: config.toml:2:8: vehicle.mass: expected a number in \\(0, ")
  quad_sim_case(config_nan 2 "--config|config.toml" CONFIG_TEXT "[scenario]\nradius = nan\n"
                STDERR "--config: config.toml:2:10: scenario.radius: expected a number")
  quad_sim_case(config_wrong_type 2 "--config|config.toml" CONFIG_TEXT "[scenario]\ntraj = 3\n"
                STDERR "config.toml:2:8: scenario.traj: expected a string \\(hover\\|step.*got an integer")
  # every key has a type: no number as a string, no scalar as an array, no flag as a string
  quad_sim_case(config_number_as_string 2 "--config|config.toml" CONFIG_TEXT "[scenario]\nduration = \"1.0\"\n"
                STDERR "config.toml:2:12: scenario.duration: expected a number, got a string")
  quad_sim_case(config_array_for_number 2 "--config|config.toml" CONFIG_TEXT "[vehicle]\nmass = [0.5]\n"
                STDERR "config.toml:2:8: vehicle.mass: expected a number, got an array")
  quad_sim_case(config_flag_as_string 2 "--config|config.toml" CONFIG_TEXT "[plant]\nrotor_feedback = \"false\"\n"
                STDERR "config.toml:2:18: plant.rotor_feedback: expected true or false \\(a boolean\\), got a string")
  quad_sim_case(config_vector_as_string 2 "--config|config.toml" CONFIG_TEXT "[scenario]\ncenter = \"0,0,2\"\n"
                STDERR "config.toml:2:10: scenario.center: expected an array of numbers \\[X,Y,Z\\], got a string")
  quad_sim_case(config_float_for_integer 2 "--config|config.toml" CONFIG_TEXT "[noise]\nseed = 3.0\n"
                STDERR "noise.seed: expected a whole number \\(an integer\\), got a floating-point number")
  quad_sim_case(config_overridden 0 "--config|config.toml|--duration|0.5|--out|o.csv" CONFIG_TEXT "[scenario]\nduration = 2.0\n"
                LAST_LINE "^# complete: 501 rows$" LAST_LINE_FILE o.csv)
  # A locale with a decimal comma, made in the build tree (localedef, from Debian's locales
  # package) for the tests that show numbers do not follow the locale; they fail without it.
  file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/locale)
  add_test(NAME comma_locale COMMAND localedef -i de_DE -f UTF-8 ${CMAKE_CURRENT_BINARY_DIR}/locale/de_DE.UTF-8)
  set_tests_properties(comma_locale PROPERTIES FIXTURES_SETUP comma_locale)
  add_test(NAME sim_numbers_in_a_comma_locale COMMAND quadsmc_sim_tests "Numbers parse and print the same whatever the locale")
  add_test(NAME quad_sim_locale_ignored
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/quad_sim/locale_case.sh $<TARGET_FILE:quad_sim> ${cli_work}/locale_ignored)
  set_tests_properties(sim_numbers_in_a_comma_locale quad_sim_locale_ignored PROPERTIES FIXTURES_REQUIRED comma_locale
                       ENVIRONMENT "LOCPATH=${CMAKE_CURRENT_BINARY_DIR}/locale" FAIL_REGULAR_EXPRESSION "No tests ran")
  quad_sim_case(diverged 3 "--plant|rigid|--disturbance-torque|2,0,0|--max-tracking-tilt|3|--out|run.csv"
                STDERR "diverged at t = [0-9.]+ s: tilt beyond 1.4 rad" ABSENT run.csv PRESENT run.FAILED.csv
                LAST_LINE "^# FAILED at t = " LAST_LINE_FILE run.FAILED.csv)
  # twice the modelled mass: the vehicle sinks until it leaves the 2 m envelope
  quad_sim_case(tracking_lost 3 "--traj|hover|--plant|rigid|--mass-error|1|--out|run.csv"
                STDERR "tracking lost at t = 0.8[0-9]+ s: error 2.00[0-9]+ m" PRESENT run.FAILED.csv
                LAST_LINE "^# FAILED at t = " LAST_LINE_FILE run.FAILED.csv)
  quad_sim_case(designed_gains 0 "--vehicle|crazyflie|--design-gains|--control-rate|500|--duration|2|--out|cf.csv"
                STDERR "crazyflie vehicle, designed gains" PRESENT cf.csv)
  quad_sim_case(gains_warning 0 "--vehicle|crazyflie|--control-rate|500|--duration|1|--no-output"
                STDERR "warning: gains: attitude bandwidth above half the motor bandwidth")
  quad_sim_case(budget_range 2 "--budget-mass|0.9|--no-output"
                STDERR "--budget-mass: expected a number in \\[0, 0.8\\], got 0.9")
  # configurations that cannot fly are refused before anything flies, naming the rule
  quad_sim_case(design_control_rate 2 "--vehicle|crazyflie|--design-gains|--control-rate|5|--no-output"
                STDERR "--design-gains: design: the control rate allows an attitude bandwidth pi f_c / 10 below 3 rad/s")
  quad_sim_case(design_slow_motors 2 "--vehicle|crazyflie|--design-gains|--motor-time-constant|1|--no-output"
                STDERR "time_constant at most 0.167 s")
  quad_sim_case(design_wind_budget 2 "--vehicle|crazyflie|--design-gains|--budget-wind|50|--no-output"
                STDERR "the wind budget's drag on the lightest vehicle")
  quad_sim_case(motor_lag_below_step 2 "--vehicle|crazyflie|--motor-time-constant|0.0001|--no-output"
                STDERR "--dt: 0.001 s is above half the motor time constant 1e-04 s")
  quad_sim_case(dc_rotors_need_dc_motor 2 "--vehicle|crazyflie|--rotors|dc|--no-output"
                STDERR "--rotors: plant rotors dc_motor: the vehicle's rotor has no DC-motor constants")
  quad_sim_case(plot 0 "--duration|2|--out|p.csv|--plot|figs"
                PRESENT "figs/fig3_path.png|figs/fig4_tracking.png|figs/fig5_errors.png|figs/fig6_attitude.png|figs/rotors.png|figs/surfaces.png")

  # Output files, signals and resumed batches (bash: signals, FIFOs, device nodes).
  foreach(case device_node dev_full_stdout dev_stdout fifo symlink readonly umask signal_INT signal_TERM signal_HUP sigpipe
               orphan batch_resume batch_signal failed_readonly two_writers full_disk full_tmpfs fifo_no_reader plot_child
               bad_resume_rows flight_two_writers)
    add_test(NAME quad_sim_output_${case}
      COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/quad_sim/output_safety.sh $<TARGET_FILE:quad_sim> ${cli_work}/output_${case} ${case}
            $<OR:$<BOOL:${QUADSMC_SANITIZE}>,$<BOOL:${QUADSMC_TSAN}>>)
    set_tests_properties(quad_sim_output_${case} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
  endforeach()
  set_tests_properties(quad_sim_output_batch_resume quad_sim_output_two_writers PROPERTIES RUN_SERIAL ON)
  # three batches each: minutes under ASan on a loaded 2-core machine
  set_tests_properties(quad_sim_output_batch_resume quad_sim_output_two_writers quad_sim_output_full_disk
                       PROPERTIES TIMEOUT 600)

  # Campaigns: shards and threads give the single run's bytes; resume after SIGKILL; report;
  # bad files and merges refused.
  foreach(case shards_identical report resume bad_files bad_merges full_disk full_tmpfs bad_resume_rows two_writers
               grammar flight_diverges degenerate_uncertain short_flights)
    add_test(NAME quad_sim_campaign_${case}
      COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/quad_sim/campaign_test.sh $<TARGET_FILE:quad_sim> ${cli_work}/campaign_${case} ${case}
              $<OR:$<BOOL:${QUADSMC_SANITIZE}>,$<BOOL:${QUADSMC_TSAN}>>)
    set_tests_properties(quad_sim_campaign_${case} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
  endforeach()
  set_tests_properties(quad_sim_campaign_resume quad_sim_campaign_two_writers PROPERTIES RUN_SERIAL ON)
  add_test(NAME quad_sim_rotor_thrust_loss_in_the_plant
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/quad_sim/rotor_loss_test.sh $<TARGET_FILE:quad_sim> ${cli_work}/rotor_loss)
  quad_sim_case(bad_rotor_thrust_loss 2 "--rotor-thrust-loss|0.2,0,0,0.95" STDERR
                "--rotor-thrust-loss: expected a number in \\[0, 0.9\\], got 0.95")
  # quad_sim compare: its report's bytes, its figures against quad_sim's own flights, its refusals.
  foreach(case same_bytes same_as_quad_sim figures refusals)
    add_test(NAME quad_sim_compare_${case}
      COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/quad_sim/compare_test.sh $<TARGET_FILE:quad_sim> ${cli_work}/compare_${case}
              ${case})
    set_tests_properties(quad_sim_compare_${case} PROPERTIES TIMEOUT 300)
  endforeach()
  # A one-node Slurm cluster brought up and stopped by the test (root, slurm-wlm and munge).
  add_test(NAME slurm_campaign_four_shards
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm/slurm_test.sh $<TARGET_FILE:quad_sim> ${PROJECT_SOURCE_DIR}
            ${cli_work}/slurm)
  set_tests_properties(slurm_campaign_four_shards PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600 RUN_SERIAL ON)

  # The AVX2 kernels' object defines nothing the rest of the program could take from it at link
  # time, and has no fused multiply-add.
  if(TARGET quadsmc_lanes_avx2)
    add_test(NAME lanes_avx2_kernel_isolated
      COMMAND ${CMAKE_COMMAND} "-DOBJECTS=$<TARGET_OBJECTS:quadsmc_lanes_avx2>" -DNM=${CMAKE_NM}
              -DOBJDUMP=${CMAKE_OBJDUMP} -P ${CMAKE_CURRENT_SOURCE_DIR}/quad_sim/lanes_isolation.cmake)
  endif()
  add_test(NAME quad_sim_batch_same_whatever_the_threads
    COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:quad_sim> -DWORK=${cli_work}/batch
            -P ${CMAKE_CURRENT_SOURCE_DIR}/quad_sim/batch_threads.cmake)
  foreach(baseline geometric pid)
    add_test(NAME quad_sim_batch_${baseline}_same_whatever_the_threads
      COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:quad_sim> -DWORK=${cli_work}/batch_${baseline}
              -DCONTROLLER=${baseline} -P ${CMAKE_CURRENT_SOURCE_DIR}/quad_sim/batch_threads.cmake)
  endforeach()
  quad_sim_case(bad_batch 2 "--batch|-3" STDERR "--batch: expected a whole number in \\[0, 100000000\\], got -3")
  quad_sim_case(baseline_on_paper_plant 2 "--controller|geometric|--duration|1" STDERR
                "--controller geometric: the baselines compute a rigid body's torques, not the paper model's eq. \\(1\\)")
  quad_sim_case(bad_controller 2 "--controller|lqr" STDERR "--controller: expected one of smc, geometric, pid, got 'lqr'")
  # A small fault campaign; the long one (100,000 scenarios) is a documented command.
  add_test(NAME fault_campaign_small COMMAND quadsmc_fault_campaign --scenarios 200 --updates 2000 --seed 1)
  set_tests_properties(fault_campaign_small PROPERTIES PASS_REGULAR_EXPRESSION " passed, 0 failed" TIMEOUT 600)
  add_test(NAME quad_sim_determinism
    COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:quad_sim> -DWORK=${cli_work}/determinism
            -P ${CMAKE_CURRENT_SOURCE_DIR}/quad_sim/determinism.cmake)
endif()

# Firmware drop-in: cross-build, QEMU, host agreement, size, stack, instructions.
add_executable(quadsmc_fw_golden firmware/golden_tool.cpp)
target_link_libraries(quadsmc_fw_golden PRIVATE quadsmc_c_tested quadsmc_warnings)
target_compile_options(quadsmc_fw_golden PRIVATE -ffp-contract=off)  # as the firmware build
# The budgets of a flight build, per controller (never raise them quietly): 512 B of stack for
# each; instructions per controller update (the C++ update with everything it calls) and per C API
# update (the conversion from the estimator's state added). The sliding-mode controller: 1150 and
# 1800 (measured 1142 and 1622, the paper's preset: no reference model, no drag adaptation).
set(QUADSMC_FW_MAX_STACK 512 CACHE STRING "stack budget of one controller update on the target (bytes)")
set(QUADSMC_FW_MAX_INSTRUCTIONS_C_API 1800 CACHE STRING "instruction budget of one C API update on the target")
set(QUADSMC_FW_MAX_INSTRUCTIONS 1150 CACHE STRING "instruction budget of one controller update on the target (Cortex-M4F, -O2)")
# The super-twisting law and the baselines fly the Crazyflie with their designed gains at 500 Hz
# (its X airframe's general mixer and first-order rotors; the super-twisting design's command
# filter): super-twisting 1850 and 2320 instructions, 560 B (measured 1795 and 2255, 504 B); the
# geometric controller 1620 and 2100, 640 B (measured 1569 and 2029, 568 B); the PID 1640 and
# 2120, 640 B (measured 1580 and 2040, 520 B).
set(fw_budget_sliding_mode ${QUADSMC_FW_MAX_INSTRUCTIONS} ${QUADSMC_FW_MAX_INSTRUCTIONS_C_API} ${QUADSMC_FW_MAX_STACK})
set(fw_budget_super_twisting 1850 2320 560)
set(fw_budget_geometric 1620 2100 640)
set(fw_budget_pid 1640 2120 640)
find_program(ARM_GCC arm-none-eabi-gcc)
find_program(QEMU_ARM qemu-system-arm)
foreach(fw_controller sliding_mode super_twisting geometric pid)
  set(fw_test firmware_cortex_m4f_qemu)
  if(NOT fw_controller STREQUAL "sliding_mode")
    set(fw_test firmware_cortex_m4f_qemu_${fw_controller})
  endif()
  list(GET fw_budget_${fw_controller} 0 fw_max_instructions)
  list(GET fw_budget_${fw_controller} 1 fw_max_instructions_c_api)
  list(GET fw_budget_${fw_controller} 2 fw_max_stack)
  if(ARM_GCC AND QEMU_ARM)
    add_test(NAME ${fw_test}
      COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/${fw_test}
              -DGOLDEN_TOOL=$<TARGET_FILE:quadsmc_fw_golden> -DGENERATOR=${CMAKE_GENERATOR}
              -DCONTROLLER=${fw_controller} -DMAX_STACK=${fw_max_stack}
              -DMAX_INSTRUCTIONS=${fw_max_instructions} -DMAX_INSTRUCTIONS_C_API=${fw_max_instructions_c_api}
              -DMAX_ERROR_FULL_SCALE=1e-5
              -P ${CMAKE_CURRENT_SOURCE_DIR}/firmware/firmware_test.cmake)
    set_tests_properties(${fw_test} PROPERTIES TIMEOUT 900)
  else()
    add_test(NAME ${fw_test} COMMAND ${CMAKE_COMMAND} -E echo
      "SKIPPED: arm-none-eabi-gcc or qemu-system-arm not found (apt-get install gcc-arm-none-eabi libstdc++-arm-none-eabi-newlib libnewlib-arm-none-eabi qemu-system-arm)")
    set_tests_properties(${fw_test} PROPERTIES SKIP_REGULAR_EXPRESSION "SKIPPED:")
  endif()
endforeach()

# The documentation: every link and quoted path resolves, nothing outside the repository is
# cited, the README stays short and its measured figures name the version that measured them.
# docs/px4.md's example compiles as it stands and holds a hover.
add_test(NAME docs_px4_example_compiles_and_hovers
  COMMAND ${CMAKE_COMMAND} -DDOC=${PROJECT_SOURCE_DIR}/docs/px4.md -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DWORK=${CMAKE_CURRENT_BINARY_DIR} -DCXX=${CMAKE_CXX_COMPILER} -DEIGEN_INCLUDE=${EIGEN3_INCLUDE_DIR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/docs/px4_example_test.cmake)
add_test(NAME docs_links_paths_and_versions
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/docs_test.cmake)

# The Python package: built and installed into the virtual environment QUADSMC_PYTHON_VENV as
# `pip install .` does, then its pytest files, each a test.
if(TARGET quad_sim)
set(QUADSMC_PYTHON_VENV "${PROJECT_SOURCE_DIR}/.venv" CACHE PATH "Virtual environment the Python tests install into")
add_executable(quadsmc_c_api_replay python/c_api_replay.c)
target_link_libraries(quadsmc_c_api_replay PRIVATE quadsmc_c_tested m)
set_source_files_properties(python/c_api_replay.c PROPERTIES COMPILE_OPTIONS "-std=c99;-Wall;-Wextra;-Werror")
set(python_run ${CMAKE_CURRENT_SOURCE_DIR}/python/run.sh)
add_test(NAME python_package_install
         COMMAND sh ${python_run} install ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR} ${QUADSMC_PYTHON_VENV})
set_tests_properties(python_package_install PROPERTIES FIXTURES_SETUP python_package)
foreach(test_file test_package.py test_controller.py test_fuzz.py test_plant.py test_sim.py test_rotorpy.py test_geometric.py
                  test_examples.py
                  test_crazyflie_in_the_loop.py)
  string(REPLACE ".py" "" name ${test_file})
  add_test(NAME python_package_${name}
           COMMAND sh ${python_run} ${test_file} ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR} ${QUADSMC_PYTHON_VENV}
                   $<TARGET_FILE:quadsmc_c_api_replay> $<TARGET_FILE:quad_sim>)
  set_tests_properties(python_package_${name} PROPERTIES FIXTURES_REQUIRED python_package)
endforeach()
endif()
