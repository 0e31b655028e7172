# quadsmc as a Crazyflie out-of-tree controller. Build it against a crazyflie-firmware checkout:
#   make CRAZYFLIE_BASE=/path/to/crazyflie-firmware -j$(nproc)
# The firmware's Kbuild system does the build (src/Kbuild says what); app-config enables the app
# layer and selects the out-of-tree controller.
CRAZYFLIE_BASE ?= ../../../crazyflie-firmware

OOT_CONFIG := $(PWD)/app-config

# quadsmc's C API is C++: link with the C++ driver.
OOT_USES_CXX := 1

include $(CRAZYFLIE_BASE)/tools/make/oot.mk
