# The controller core as firmware: cross-build for Cortex-M4F, run under QEMU mps2-an386,
# compare with the host, and report and bound size, stack and instructions per update.
#   -DSOURCE_DIR -DWORK -DGOLDEN_TOOL -DGENERATOR -DCONTROLLER (sliding_mode, super_twisting, geometric,
#   pid) -DMAX_STACK
#   -DMAX_INSTRUCTIONS -DMAX_INSTRUCTIONS_C_API -DMAX_ERROR_FULL_SCALE
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  set(run_out "${out}" PARENT_SCOPE)
  set(run_err "${err}" PARENT_SCOPE)
endfunction()

set(ticks 400)
set(controller_names_sliding_mode "SlidingModeController::update")
set(controller_names_super_twisting "SlidingModeController::update, super-twisting")
set(controller_names_geometric "GeometricController::update")
set(controller_names_pid "PidController::update")
set(controller_name "${controller_names_${CONTROLLER}}")
if(NOT controller_name)
  message(FATAL_ERROR "CONTROLLER must be sliding_mode, super_twisting, geometric or pid, not '${CONTROLLER}'")
endif()
run(${GOLDEN_TOOL} generate ${WORK} ${ticks} ${CONTROLLER})
run(${CMAKE_COMMAND} -S ${SOURCE_DIR}/firmware -B ${WORK}/build -G ${GENERATOR}
    -DCMAKE_TOOLCHAIN_FILE=${SOURCE_DIR}/cmake/arm-none-eabi.cmake -DGOLDEN_DIR=${WORK} -DFW_CONTROLLER=${CONTROLLER})
run(${CMAKE_COMMAND} --build ${WORK}/build)
set(elf ${WORK}/build/quadsmc_fw.elf)
file(GLOB_RECURSE controller_obj ${WORK}/build/*quadsmc_c.cpp.obj ${WORK}/build/*quadsmc_c.cpp.o)
file(GLOB_RECURSE controller_su ${WORK}/build/*quadsmc_c.cpp.su ${WORK}/build/*quadsmc_c.su)

# 1. No heap, no exceptions, no RTTI anywhere in the image; no double helpers in the controller.
run(arm-none-eabi-nm ${elf})
foreach(symbol malloc free calloc realloc _Znwj _Znaj _ZdlPv _ZdaPv _ZdlPvj __cxa_throw __cxa_allocate_exception
               __gxx_personality_v0 __cxa_begin_catch _ZTVN10__cxxabiv117__class_type_infoE)
  if(run_out MATCHES "[ \t]${symbol}\n")
    message(FATAL_ERROR "the image links ${symbol}")
  endif()
endforeach()
# The image's float controller may call no double helper (the C API's object holds the double
# functions too, which --gc-sections drops: the image is what flies).
run(arm-none-eabi-nm ${elf})
if(run_out MATCHES "__aeabi_d|__aeabi_[fil]2d|__aeabi_d2")
  string(REGEX MATCHALL "__aeabi_[a-z0-9]+" helpers "${run_out}")
  message(FATAL_ERROR "the controller calls double-precision helpers: ${helpers}")
endif()
run(arm-none-eabi-nm -u ${controller_obj})
string(REGEX MATCHALL "[a-z_0-9]+f\n" libm "${run_out}")
string(REPLACE "\n" " " libm "${libm}")
message(STATUS "controller object imports: ${libm}(newlib libm, float only)")

# 2. Code size in the image (after --gc-sections; libm not included): the C wrapper (the C
# functions, their struct conversions, the estimator-state conversion) and the controller (all
# other quadsmc and Eigen code), from the symbol table.
run(arm-none-eabi-nm -S -C --size-sort ${elf})
string(REPLACE "\n" ";" symbols "${run_out}")
set(text_wrapper 0)
set(text_controller 0)
foreach(line ${symbols})
  if(line MATCHES "^[0-9a-f]+ ([0-9a-f]+) [TtWw] (.*)$")
    math(EXPR size "0x${CMAKE_MATCH_1}")
    set(name "${CMAKE_MATCH_2}")
    if(name MATCHES "^quadsmc_(init|init_geometric|init_pid|update|reset|vehicle_preset|config_preset|config_design|geometric_config_design|pid_config_design)_[fd]$|^\\(anonymous namespace\\)::(init|update|reset|vehicle_preset|config_preset|config_design|geometric_config_design|pid_config_design|baseline_design|design_inputs|from_c|to_c|instance_of|kind_in)|from_estimator|body_vector_to|rotation_of")
      math(EXPR text_wrapper "${text_wrapper} + ${size}")
    elseif(name MATCHES "quadsmc|Eigen")
      math(EXPR text_controller "${text_controller} + ${size}")
    endif()
  endif()
endforeach()
file(GLOB_RECURSE host_obj ${WORK}/build/*controller_tu.cpp.obj ${WORK}/build/*controller_tu.cpp.o)
run(arm-none-eabi-size ${host_obj})  # the flight software's side: the controller's storage and the structs
string(REGEX MATCH "\n *([0-9]+)[ \t]+([0-9]+)[ \t]+([0-9]+)" _ "${run_out}")
set(data ${CMAKE_MATCH_2})
set(bss ${CMAKE_MATCH_3})

# 3. Run under QEMU; outputs against the host's.
set(qemu qemu-system-arm -machine mps2-an386 -cpu cortex-m4 -nographic -monitor none -serial none
         -semihosting-config enable=on,target=native -kernel ${elf})
execute_process(COMMAND ${qemu} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 120)
file(WRITE ${WORK}/target.txt "${out}${err}")  # semihosting writes to QEMU's standard error
if(NOT rc EQUAL 0 OR NOT "${out}${err}" MATCHES "DONE")
  message(FATAL_ERROR "QEMU run failed (${rc}):\n${out}\n${err}")
endif()
string(REGEX MATCH "STACK ([0-9]+)" _ "${err}${out}")
set(stack_measured ${CMAKE_MATCH_1})
run(${GOLDEN_TOOL} compare ${WORK}/golden_expected.txt ${WORK}/target.txt ${MAX_ERROR_FULL_SCALE} ${CONTROLLER})
string(REPLACE "\n" "\n-- " compare_report "${run_out}")
message(STATUS "${compare_report}")

# 4. Static stack: the frames on the update's call chain, from -fstack-usage.
file(STRINGS ${controller_su} su_lines)
set(stack_static 0)
foreach(line ${su_lines})
  if(line MATCHES "= double|<double>")  # the double API: not in the float image
    continue()
  endif()
  if(line MATCHES "(quadsmc_update_f|update<float>|update_instance|from_estimator|::update\\(|::drive_rotors\\(|::drive\\(|::mix\\(|::safe_output\\()[^\t]*\t([0-9]+)")
    math(EXPR stack_static "${stack_static} + ${CMAKE_MATCH_2}")
  endif()
endforeach()

# 5. Instructions per update: QEMU single-step exec trace between the two markers.
run(arm-none-eabi-nm ${elf})
string(REGEX MATCH "([0-9a-f]+) T fw_mark_begin" _ "${run_out}")
set(begin ${CMAKE_MATCH_1})
string(REGEX MATCH "([0-9a-f]+) T fw_mark_end" _ "${run_out}")
set(end ${CMAKE_MATCH_1})
string(REGEX MATCH "([0-9a-f]+) T fw_update_begin" _ "${run_out}")
set(update_begin ${CMAKE_MATCH_1})
string(REGEX MATCH "([0-9a-f]+) T fw_update_end" _ "${run_out}")
set(update_end ${CMAKE_MATCH_1})
string(REGEX MATCH "([0-9a-f]+) T quadsmc_c_profile_begin" _ "${run_out}")
set(inner_begin ${CMAKE_MATCH_1})
string(REGEX MATCH "([0-9a-f]+) T quadsmc_c_profile_end" _ "${run_out}")
set(inner_end ${CMAKE_MATCH_1})
execute_process(COMMAND ${qemu} -singlestep -d exec,nochain -D ${WORK}/trace.log
                RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET TIMEOUT 600)
# the C++ update alone: between the C API's profile hooks
run(${GOLDEN_TOOL} count ${WORK}/trace.log ${begin} ${end} ${inner_begin} ${inner_end} ${ticks})
string(REGEX MATCH "INSTRUCTIONS_PER_UPDATE ([0-9]+)" _ "${run_out}")
set(instructions ${CMAKE_MATCH_1})
string(REGEX MATCH "INSTRUCTIONS_PER_TICK_WITH_WRAPPER ([0-9]+)" _ "${run_out}")
set(instructions_tick ${CMAKE_MATCH_1})
# the C API's update, conversions included
run(${GOLDEN_TOOL} count ${WORK}/trace.log ${begin} ${end} ${update_begin} ${update_end} ${ticks})
string(REGEX MATCH "INSTRUCTIONS_PER_UPDATE ([0-9]+)" _ "${run_out}")
set(instructions_c_api ${CMAKE_MATCH_1})
math(EXPR instructions_wrapper "${instructions_c_api} - ${instructions}")
file(REMOVE ${WORK}/trace.log)

message(STATUS "quadsmc firmware figures, ${CONTROLLER} (Cortex-M4F, -O2, float, QEMU mps2-an386):")
message(STATUS "  code in the image: controller ${text_controller} B, C wrapper ${text_wrapper} B (libm not included); "
               "RAM: ${bss} B of static storage (the C API's controller storage, state, setpoint and output structs), data ${data} B")
message(STATUS "  stack of one update: ${stack_measured} B measured (painted stack, wrapper included; budget ${MAX_STACK} B), "
               "${stack_static} B static sum of the frames on its call chain (-fstack-usage; libm frames not included)")
message(STATUS "  instructions per update: ${instructions} (${controller_name} with everything it calls, "
               "libm included; budget ${MAX_INSTRUCTIONS}); ${instructions_c_api} through the C API (the wrapper adds "
               "${instructions_wrapper}: estimator state to Euler angles, structs in and out; budget ${MAX_INSTRUCTIONS_C_API}); "
               "${instructions_tick} per tick with the example's copying in and out")
if(stack_measured GREATER MAX_STACK)
  message(FATAL_ERROR "stack ${stack_measured} B over the ceiling of ${MAX_STACK} B")
endif()
if(instructions GREATER MAX_INSTRUCTIONS)
  message(FATAL_ERROR "${instructions} instructions per update, over the ceiling of ${MAX_INSTRUCTIONS}")
endif()
if(instructions_c_api GREATER MAX_INSTRUCTIONS_C_API)
  message(FATAL_ERROR "${instructions_c_api} instructions per C API update, over the ceiling of ${MAX_INSTRUCTIONS_C_API}")
endif()
