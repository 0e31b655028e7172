/* The host build of the app (loop/bindings.py): quadsmc_controller.c includes FreeRTOS only for
 * its idle app task, appMain, which the stabilizer never calls. FreeRTOSConfig.h's tick
 * conversion, so appMain compiles unchanged. */
#pragma once
#include <stdint.h>
#define M2T(milliseconds) ((uint32_t)(milliseconds))
