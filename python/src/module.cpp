// quadsmc._core: the library's vehicles, configurations, controller and plants, and quad_sim's
// flights, batches and campaigns (python/quadsmc wraps it in Python's terms).
#include "convert.hpp"

NB_MODULE(_core, m) {
  m.doc() = "quadsmc: sliding-mode control of quadrotors (native core)";
  m.attr("__version__") = QUADSMC_VERSION_STRING;
  quadsmc::python::bind_vehicle(m);
  quadsmc::python::bind_config(m);
  quadsmc::python::bind_controller(m);
  quadsmc::python::bind_plant(m);
  quadsmc::python::bind_sim(m);
}
