/* Exists only for the plug-in loader tests: the right ABI version but no sr3_controller_step,
 * so loading it must be refused with that entry point named. */
#include "simrob3d/controller_api.h"

uint32_t sr3_controller_api_version(void) {
  return SR3_CONTROLLER_API_VERSION;
}

/* Any non-null handle will do: nothing is ever stored in it. */
static char instance;

void* sr3_controller_create_v2(const SR3_RobotInfo* robot, char* error, uint32_t size) {
  (void)robot;
  (void)error;
  (void)size;
  return &instance;
}

void sr3_controller_destroy(void* controller) {
  (void)controller;
}
