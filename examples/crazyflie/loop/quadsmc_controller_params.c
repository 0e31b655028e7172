/* The app's controller file as the firmware compiles it, and what the firmware's parameter
 * subsystem does when a client sets two of its parameters over the radio: ctrlSmc.mass, then
 * ctrlSmc.apply = 1, whose callback asks for the retune at the next tick. In-the-loop flights
 * use it to tell the app the plant's mass, as they tell Lee and Mellinger theirs. */
#include "quadsmc_controller.c"

void quadsmcSetMassParameter(float mass_kg) {
  g_app.vehicle.mass = mass_kg;
  g_apply = 1;
  request_apply();
}
