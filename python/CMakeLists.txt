# The Python package's native core, quadsmc._core (nanobind), and its type stubs. Built by
# `pip install .` (scikit-build-core, pyproject.toml) or with -DQUADSMC_BUILD_PYTHON=ON.
find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
if(NOT nanobind_ROOT)
  execute_process(COMMAND "${Python_EXECUTABLE}" -m nanobind --cmake_dir
                  OUTPUT_STRIP_TRAILING_WHITESPACE OUTPUT_VARIABLE nanobind_ROOT RESULT_VARIABLE nanobind_found)
  if(NOT nanobind_found EQUAL 0)
    message(FATAL_ERROR "quadsmc: nanobind not found for ${Python_EXECUTABLE} (pip install nanobind)")
  endif()
endif()
find_package(nanobind CONFIG REQUIRED)

# NOMINSIZE: the controller's update is the hot path; same flags as quad_sim otherwise.
nanobind_add_module(_core NB_STATIC NOMINSIZE
  src/module.cpp src/convert.cpp src/vehicle.cpp src/config.cpp src/controller.cpp src/plant.cpp src/sim.cpp)
target_link_libraries(_core PRIVATE quadsmc_sim quadsmc::quadsmc)

nanobind_add_stub(_core_stub MODULE _core OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/_core.pyi
                  PYTHON_PATH $<TARGET_FILE_DIR:_core> DEPENDS _core)

install(TARGETS _core LIBRARY DESTINATION quadsmc COMPONENT python)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/_core.pyi DESTINATION quadsmc COMPONENT python)
