/* Exists only for the plug-in loader tests: a version 2 controller that refuses to start and
 * gives as its reason the first line of the configuration it was handed, so that a test can see
 * the configuration arrive and the reason come back. */
#include <stdio.h>
#include <string.h>

#include "simrob3d/controller_api.h"

uint32_t sr3_controller_api_version(void) {
  return SR3_CONTROLLER_API_VERSION;
}

void* sr3_controller_create_v2(const SR3_RobotInfo* robot, char* error, uint32_t size) {
  const char* config = robot != NULL && robot->config != NULL ? robot->config : "";
  const size_t line = strcspn(config, "\n");
  snprintf(error, size, "configuration starts with \"%.*s\"", (int)line, config);
  return NULL;
}

int sr3_controller_step(void* controller, const SR3_SensorFrame* frame, SR3_Command* command) {
  (void)controller;
  (void)frame;
  (void)command;
  return 1;
}

void sr3_controller_destroy(void* controller) {
  (void)controller;
}
