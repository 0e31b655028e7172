/* The app's controller file as the firmware compiles it, and what the firmware's parameter
 * subsystem does when a client sets its parameters over the radio: ctrlSmc.mass (or ctrlSmc.law
 * with ki_x/y/z), then ctrlSmc.apply = 1, whose callback asks for the retune at the next tick.
 * In-the-loop flights use it to tell the app the plant's mass, as they tell Lee and Mellinger
 * theirs, and to choose its law. */
#include "quadsmc_controller.c"

void quadsmcSetMassParameter(float mass_kg) {
  g_app.vehicle.mass = mass_kg;
  g_apply = 1;
  request_apply();
}

/* ctrlSmc.law = law; with 1 (super-twisting) ki_x, ki_y, ki_z = 0 as that law needs; then apply. */
void quadsmcSetLawParameter(int law) {
  int i;
  g_app.config.algorithm = (quadsmc_algorithm)law;
  if (law == QUADSMC_ALGORITHM_SUPER_TWISTING) {
    for (i = 0; i < 3; ++i) g_app.config.integral_gain[i] = 0.0f;
  }
  g_apply = 1;
  request_apply();
}
