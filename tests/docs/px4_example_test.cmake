# docs/px4.md's example as it stands in the document: its ```cpp block is compiled inside a
# harness that gives it PX4-like topics (a vehicle hovering 1 m up, NED, yawed 30 degrees, and a
# setpoint at the same place), and run: the thrust must hold the vehicle (m g within 2 %) and
# the torque be small.
#   cmake -DDOC=docs/px4.md -DSOURCE_DIR=... -DWORK=... -DCXX=c++ -DEIGEN_INCLUDE=... -P px4_example_test.cmake
file(READ "${DOC}" doc)
string(FIND "${doc}" "```cpp\n" begin)
if(begin EQUAL -1)
  message(FATAL_ERROR "${DOC}: no ```cpp block")
endif()
math(EXPR begin "${begin} + 7")
string(SUBSTRING "${doc}" ${begin} -1 rest)
string(FIND "${rest}" "```" end)
string(SUBSTRING "${rest}" 0 ${end} example)
# the example's #include lines go first, the rest into the tick
string(REGEX MATCHALL "#include[^\n]*\n" includes "${example}")
string(REGEX REPLACE "#include[^\n]*\n" "" body "${example}")
string(JOIN "" includes ${includes})
file(WRITE "${WORK}/px4_example.cpp" "${includes}
#include <cmath>
#include <cstdio>
struct { float x, y, z, vx, vy, vz; } lpos = {0.2f, -0.1f, -1.0f, 0, 0, 0};
struct { float q[4]; } att = {{0.96592583f, 0, 0, 0.25881905f}};  // 30 degrees of yaw, FRD to NED
struct { float xyz[3]; } rates = {{0, 0, 0}};
struct { float position[3], velocity[3], acceleration[3], yaw, yawspeed; } traj = {
    {0.2f, -0.1f, -1.0f}, {0, 0, 0}, {0, 0, 0}, 0.52359878f, 0};
const quadsmc::VehicleParams<float> vehicle = quadsmc::presets::crazyflie<float>();
quadsmc::SlidingModeController<float> smc(vehicle, quadsmc::presets::crazyflie_config<float>(500.0f));
quadsmc::ControlOutput<float> out;
const float dt = 0.002f;
quadsmc::Vector3<float> tick() {
${body}  return torque_frd;
}
int main() {
  quadsmc::Vector3<float> torque = tick();
  for (int k = 0; k < 10; ++k) torque = tick();
  const float weight = vehicle.mass * vehicle.gravity;
  std::printf(\"thrust %g N (m g %g N), torque %g %g %g N m, status %#x\\n\", double(out.thrust), double(weight),
              double(torque[0]), double(torque[1]), double(torque[2]), unsigned(out.status));
  const bool holds = std::fabs(out.thrust - weight) < 0.02f * weight && torque.norm() < 1e-4f;
  return holds && smc.config_error() == nullptr ? 0 : 1;
}
")
execute_process(COMMAND ${CXX} -std=c++17 -O1 -Wall -Wextra -Werror -I${SOURCE_DIR}/include -isystem ${EIGEN_INCLUDE}
                        ${WORK}/px4_example.cpp -o ${WORK}/px4_example
                RESULT_VARIABLE built OUTPUT_VARIABLE log ERROR_VARIABLE log)
if(NOT built EQUAL 0)
  message(FATAL_ERROR "docs/px4.md's example does not compile:\n${log}")
endif()
execute_process(COMMAND ${WORK}/px4_example RESULT_VARIABLE flew OUTPUT_VARIABLE said)
message(STATUS "${said}")
if(NOT flew EQUAL 0)
  message(FATAL_ERROR "docs/px4.md's example does not hold a hover: ${said}")
endif()
