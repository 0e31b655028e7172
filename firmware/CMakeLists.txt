# The firmware example, built with cmake/arm-none-eabi.cmake:
#   cmake -S firmware -B build-fw -DCMAKE_TOOLCHAIN_FILE=cmake/arm-none-eabi.cmake -DGOLDEN_DIR=<dir>
#         [-DFW_CONTROLLER=sliding_mode|super_twisting|geometric|pid]
# GOLDEN_DIR holds golden_inputs.inc, written by the host tool quadsmc_fw_golden.
cmake_minimum_required(VERSION 3.16)
project(quadsmc_firmware LANGUAGES CXX)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O2")  # the flight build of the issue: -O2, NDEBUG set below
get_filename_component(QUADSMC_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/.. ABSOLUTE)
find_path(EIGEN_INCLUDE Eigen/Core PATHS /usr/include/eigen3 NO_CMAKE_FIND_ROOT_PATH REQUIRED)

set(common_options -g -std=c++17 -fno-exceptions -fno-rtti -ffunction-sections -fdata-sections -ffp-contract=off
    -fno-threadsafe-statics -Wall -Wextra -Wdouble-promotion -Werror)
set(common_definitions EIGEN_NO_MALLOC NDEBUG EIGEN_DONT_VECTORIZE)

# The controller and its C API, apart, so that their size, stack and symbols can be read off;
# the C API counts the C++ update's instructions through its profile hooks (in main.cpp).
add_library(controller OBJECT controller_tu.cpp ${QUADSMC_ROOT}/src/c_api/quadsmc_c.cpp)
target_compile_definitions(controller PRIVATE QUADSMC_C_PROFILE_HOOKS)
# The controller the example flies (controller_tu.cpp): sliding_mode, geometric or pid.
set(FW_CONTROLLER sliding_mode CACHE STRING
    "the controller the example flies: sliding_mode, super_twisting, geometric or pid")
# The C API holds that controller alone (QUADSMC_C_CONTROLLERS), as a firmware that flies one.
if(FW_CONTROLLER STREQUAL "geometric")
  target_compile_definitions(controller PRIVATE QUADSMC_FW_GEOMETRIC QUADSMC_C_CONTROLLERS=2u)
elseif(FW_CONTROLLER STREQUAL "super_twisting")
  target_compile_definitions(controller PRIVATE QUADSMC_FW_SUPER_TWISTING QUADSMC_C_CONTROLLERS=1u)
elseif(FW_CONTROLLER STREQUAL "pid")
  target_compile_definitions(controller PRIVATE QUADSMC_FW_PID QUADSMC_C_CONTROLLERS=4u)
elseif(FW_CONTROLLER STREQUAL "sliding_mode")
  target_compile_definitions(controller PRIVATE QUADSMC_C_CONTROLLERS=1u)
else()
  message(FATAL_ERROR "FW_CONTROLLER must be sliding_mode, super_twisting, geometric or pid, not '${FW_CONTROLLER}'")
endif()
target_include_directories(controller SYSTEM PRIVATE ${EIGEN_INCLUDE})
target_include_directories(controller PRIVATE ${QUADSMC_ROOT}/include)
target_compile_options(controller PRIVATE ${common_options} -fstack-usage)
target_compile_definitions(controller PRIVATE ${common_definitions})

add_executable(quadsmc_fw.elf main.cpp startup.cpp $<TARGET_OBJECTS:controller>)
target_include_directories(quadsmc_fw.elf PRIVATE ${GOLDEN_DIR})
target_compile_options(quadsmc_fw.elf PRIVATE ${common_options})
target_link_options(quadsmc_fw.elf PRIVATE -nostartfiles --specs=nano.specs -Wl,--gc-sections
                    -T${CMAKE_CURRENT_SOURCE_DIR}/mps2_an386.ld -Wl,-Map=quadsmc_fw.map)
target_link_libraries(quadsmc_fw.elf PRIVATE m)
