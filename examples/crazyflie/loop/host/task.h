/* See FreeRTOS.h beside it: appMain's delay, never called on the host. */
#pragma once
#include <stdint.h>
static inline void vTaskDelay(uint32_t ticks) { (void)ticks; }
