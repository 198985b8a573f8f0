/* Exists only for the plug-in loader tests: a controller built for ABI version 1 (no
 * configuration, no refusal reason), which a version 2 host must still load and run. It holds
 * the robot still. */
#include "simrob3d/controller_api.h"

uint32_t sr3_controller_api_version(void) {
  return 1u;
}

static char instance;

void* sr3_controller_create(const SR3_RobotInfo* robot) {
  return robot != 0 ? &instance : 0;
}

int sr3_controller_step(void* controller, const SR3_SensorFrame* frame, SR3_Command* command) {
  (void)controller;
  (void)frame;
  command->speed = 0.0;
  command->turn = 0.0;
  return 0;
}

void sr3_controller_destroy(void* controller) {
  (void)controller;
}
