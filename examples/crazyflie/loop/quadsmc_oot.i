/* Appended to the firmware's bindings/cffirmware.i: the out-of-tree controller entry points of
 * ../src/quadsmc_controller.c, the app compiled as the firmware compiles it, so Python calls it
 * exactly as the stabilizer does (controller.h), and the setters of its mass and law parameters. */
%{
#include "autoconf.h" /* CONFIG_CONTROLLER_OOT, under which controller.h declares them */
#include "controller.h"
void quadsmcSetMassParameter(float mass_kg); /* quadsmc_controller_params.c */
void quadsmcSetLawParameter(int law);
%}
void controllerOutOfTreeInit(void);
bool controllerOutOfTreeTest(void);
void controllerOutOfTree(control_t *control, const setpoint_t *setpoint, const sensorData_t *sensors,
                         const state_t *state, const stabilizerStep_t stabilizerStep);
void quadsmcSetMassParameter(float mass_kg);
void quadsmcSetLawParameter(int law);
