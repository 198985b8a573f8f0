/* Example SimRob3D controller: follows the wall on the robot's right.
 *
 * It shows what a controller built only on controller_api.h looks like, and the loader tests
 * drive it. Parameters (the scenario's [controller] parameters line), all optional:
 *   distance=M   wanted distance from the robot's centre to the wall (default 0.10 m)
 *   speed=V      cruising speed (default 0.1 m/s, never above the robot's max_speed)
 *
 * Each cycle it estimates the wall's distance and angle from the right-side readings, steers to
 * converge on the wanted distance, turns left (and slows) when something is close in front, and
 * backs out when it is about to touch it. An arc to the right finds the wall again after an
 * outside corner. Everything it remembers lives in the struct create() returns.
 *
 * It speaks ABI version 2: a refused start (bad parameters, a robot it cannot follow a wall with)
 * says why through sr3_controller_create_v2's error buffer, and the host prints that.
 *
 * Step returns 0; 1 for a null argument; 2 for a reading from a sensor or beam the robot did not
 * declare, 3 for a reading that is not a number: both mean host and controller disagree about
 * the robot. */
#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "simrob3d/controller_api.h"

#define WF_PI 3.14159265358979323846

/* One line of sight: a sonar cone, an infrared beam or one laser beam. */
typedef struct Ray {
  double x, y;      /* origin in the robot frame */
  double axis;      /* direction in (-pi, pi] */
  double half_cone; /* 0 for a beam */
  double max_range;
} Ray;

typedef struct SensorSlot {
  int32_t id;
  int32_t beams;
  int32_t first_ray;
} SensorSlot;

typedef struct WallFollower {
  int32_t kinematics;
  double wheelbase, max_turn, half_length, half_width;
  double distance, cruise;
  /* The steering law: the wanted approach angle reaches 45 degrees at approach_length from the
   * wanted distance, and the heading error is corrected over heading_length of travel. Their
   * ratio of 3 keeps the response just under critically damped. */
  double approach_length, heading_length;
  double max_curvature;
  /* Forward clearances (from the robot's centre): start turning left at front_turn, which
   * leaves room for the tightest arc; back out below front_stop. */
  double front_turn, front_stop;
  int backing_up;
  int32_t sensor_count;
  SensorSlot* sensors;
  int32_t ray_count;
  Ray* rays;
  double* ranges; /* this cycle's reading per ray */
  /* The right-side rays nearest 45 degrees ahead of and behind the perpendicular, whose two
   * echoes give the wall's angle; -1 when the robot has no such pair. */
  int32_t ahead_ray, behind_ray;
} WallFollower;

static double wrap_angle(double a) {
  return atan2(sin(a), cos(a));
}

static double clamp(double v, double lo, double hi) {
  return v < lo ? lo : (v > hi ? hi : v);
}

/* The direction inside a ray's cone nearest to `direction`: where the echo comes from when the
 * ray sees a straight wall whose perpendicular points that way. */
static double nearest_in_cone(const Ray* r, double direction) {
  return r->axis + clamp(wrap_angle(direction - r->axis), -r->half_cone, r->half_cone);
}

static int cone_contains(const Ray* r, double direction) {
  return fabs(wrap_angle(direction - r->axis)) <= r->half_cone;
}

static int on_right_side(const Ray* r) {
  return fabs(r->axis + WF_PI / 2) <= WF_PI / 4 + 1e-9;
}

static int parse_parameters(WallFollower* wf, const char* text, char* error, uint32_t size) {
  const char* p = text != NULL ? text : "";
  for (;;) {
    char key[32], value[64], *end = NULL;
    int used = 0;
    double v;
    while (isspace((unsigned char)*p))
      ++p;
    if (*p == '\0')
      return 1;
    if (sscanf(p, "%31[^= \t\n]=%63s%n", key, value, &used) != 2 || used == 0) {
      snprintf(error, size, "parameters must be key=value, got \"%s\"", p);
      return 0;
    }
    p += used;
    v = strtod(value, &end);
    if (*end != '\0' || !isfinite(v) || v <= 0) {
      snprintf(error, size, "%s must be a positive number, got \"%s\"", key, value);
      return 0;
    }
    if (strcmp(key, "distance") == 0) {
      wf->distance = v;
    } else if (strcmp(key, "speed") == 0) {
      wf->cruise = v;
    } else {
      snprintf(error, size, "unknown parameter \"%s\" (known: distance, speed)", key);
      return 0;
    }
  }
}

/* Picks the right-side ray whose axis is nearest `wanted`, provided its cone lies wholly on one
 * side of the perpendicular (otherwise where the echo came from is unknown). */
static int32_t pick_ray(const WallFollower* wf, double wanted) {
  int32_t best = -1;
  double best_gap = WF_PI / 8;
  for (int32_t i = 0; i < wf->ray_count; ++i) {
    const Ray* r = &wf->rays[i];
    const double gap = fabs(wrap_angle(r->axis - wanted));
    if (gap <= best_gap && !cone_contains(r, -WF_PI / 2)) {
      best = i;
      best_gap = gap;
    }
  }
  return best;
}

static int build_rays(WallFollower* wf, const SR3_RobotInfo* robot) {
  int32_t total = 0, k = 0;
  for (int32_t s = 0; s < robot->sensor_count; ++s) {
    if (robot->sensors[s].beams < 1)
      return 0;
    total += robot->sensors[s].beams;
  }
  wf->sensor_count = robot->sensor_count;
  wf->ray_count = total;
  wf->sensors =
      calloc((size_t)(robot->sensor_count > 0 ? robot->sensor_count : 1), sizeof *wf->sensors);
  wf->rays = calloc((size_t)(total > 0 ? total : 1), sizeof *wf->rays);
  wf->ranges = calloc((size_t)(total > 0 ? total : 1), sizeof *wf->ranges);
  if (wf->sensors == NULL || wf->rays == NULL || wf->ranges == NULL)
    return 0;
  for (int32_t s = 0; s < robot->sensor_count; ++s) {
    const SR3_SensorInfo* info = &robot->sensors[s];
    wf->sensors[s].id = info->id;
    wf->sensors[s].beams = info->beams;
    wf->sensors[s].first_ray = k;
    for (int32_t b = 0; b < info->beams; ++b, ++k) {
      Ray* r = &wf->rays[k];
      double axis = info->theta;
      r->half_cone = info->kind == SR3_SONAR ? info->aperture / 2 : 0.0;
      /* A laser's beams spread evenly over its aperture, the first at -aperture/2. */
      if (info->kind == SR3_LASER && info->beams > 1) {
        axis += -info->aperture / 2 + info->aperture * b / (info->beams - 1);
      }
      r->x = info->x;
      r->y = info->y;
      r->axis = wrap_angle(axis);
      r->max_range = info->max_range;
    }
  }
  return 1;
}

static void destroy(WallFollower* wf) {
  if (wf == NULL)
    return;
  free(wf->sensors);
  free(wf->rays);
  free(wf->ranges);
  free(wf);
}

uint32_t sr3_controller_api_version(void) {
  return SR3_CONTROLLER_API_VERSION;
}

void* sr3_controller_create_v2(const SR3_RobotInfo* robot, char* error, uint32_t size) {
  WallFollower* wf;
  int has_side = 0;
  if (robot == NULL || robot->api_version != SR3_CONTROLLER_API_VERSION) {
    snprintf(error, size, "host speaks another controller ABI version");
    return NULL;
  }
  if (robot->kinematics != SR3_DIFFERENTIAL && robot->kinematics != SR3_ACKERMANN) {
    snprintf(error, size, "unknown kinematics %d", (int)robot->kinematics);
    return NULL;
  }
  if (!(robot->max_speed > 0) || !(robot->max_turn > 0) ||
      (robot->kinematics == SR3_ACKERMANN && !(robot->wheelbase > 0))) {
    snprintf(error, size, "the robot needs positive max_speed, max_turn and wheelbase");
    return NULL;
  }
  wf = calloc(1, sizeof *wf);
  if (wf == NULL) {
    snprintf(error, size, "out of memory");
    return NULL;
  }
  wf->kinematics = robot->kinematics;
  wf->wheelbase = robot->wheelbase;
  wf->max_turn = robot->max_turn;
  wf->half_length = robot->length > 0 ? robot->length / 2 : 0.0;
  wf->half_width = robot->width > 0 ? robot->width / 2 : 0.0;
  wf->distance = 0.10;
  wf->cruise = 0.1;
  /* The sensor table is only valid during this call, so it is copied. */
  if (!parse_parameters(wf, robot->parameters, error, size)) {
    destroy(wf);
    return NULL;
  }
  if (robot->sensor_count < 0 || (robot->sensor_count > 0 && robot->sensors == NULL) ||
      !build_rays(wf, robot)) {
    snprintf(error, size, "the robot's sensor table is invalid");
    destroy(wf);
    return NULL;
  }
  for (int32_t i = 0; i < wf->ray_count; ++i)
    has_side |= on_right_side(&wf->rays[i]);
  if (!has_side) {
    snprintf(error, size, "the robot has no range sensor looking right");
    destroy(wf);
    return NULL;
  }
  if (wf->cruise > robot->max_speed)
    wf->cruise = robot->max_speed;
  wf->approach_length = 2 * wf->distance;
  wf->heading_length = wf->approach_length / 3;
  if (wf->kinematics == SR3_ACKERMANN) {
    const double steer = wf->max_turn < 1.5 ? wf->max_turn : 1.5;
    wf->max_curvature = tan(steer) / wf->wheelbase;
  } else {
    /* It can turn on the spot; an arc of half the wall distance is tight enough. */
    wf->max_curvature = 2 / wf->distance;
  }
  wf->front_turn = 1 / wf->max_curvature + wf->half_length + 2 * wf->distance;
  wf->front_stop = wf->half_length + wf->distance / 4;
  wf->ahead_ray = pick_ray(wf, -WF_PI / 4);
  wf->behind_ray = pick_ray(wf, -3 * WF_PI / 4);
  if (wf->ahead_ray < 0 || wf->behind_ray < 0)
    wf->ahead_ray = wf->behind_ray = -1;
  return wf;
}

/* Nearest obstacle straight ahead (direction 0) or straight behind (pi), measured from the
 * robot's centre along its axis; HUGE_VAL when nothing answered. A cone counts if it covers the
 * direction, its echo taken at the cone's edge (the nearest it can be); a beam counts if its
 * echo lies in the corridor the robot sweeps. */
static double clearance(const WallFollower* wf, double direction) {
  const double corridor = wf->half_width + wf->distance / 2;
  const double c = cos(direction), s = sin(direction);
  double best = HUGE_VAL;
  for (int32_t i = 0; i < wf->ray_count; ++i) {
    const Ray* r = &wf->rays[i];
    const double range = wf->ranges[i];
    double along = HUGE_VAL;
    if (!(range < r->max_range))
      continue;
    /* Wider than about 6 degrees, where the echo sits in the cone matters. */
    if (r->half_cone > 0.05) {
      if (cone_contains(r, direction)) {
        const double far_edge = fabs(wrap_angle(direction - r->axis)) + r->half_cone;
        along = c * r->x + s * r->y + range * cos(far_edge);
      }
    } else {
      const double px = r->x + range * cos(r->axis), py = r->y + range * sin(r->axis);
      const double forward = c * px + s * py, lateral = -s * px + c * py;
      if (forward > 0 && fabs(lateral) <= corridor)
        along = forward;
    }
    if (along < best)
      best = along;
  }
  return best;
}

int sr3_controller_step(void* controller, const SR3_SensorFrame* frame, SR3_Command* command) {
  WallFollower* wf = controller;
  double side = HUGE_VAL, alpha = 0, curvature, speed, front, rear;
  if (wf == NULL || frame == NULL || command == NULL ||
      (frame->reading_count > 0 && frame->readings == NULL))
    return 1;
  for (int32_t i = 0; i < wf->ray_count; ++i)
    wf->ranges[i] = wf->rays[i].max_range;
  for (int32_t k = 0; k < frame->reading_count; ++k) {
    const SR3_Reading* reading = &frame->readings[k];
    int32_t s = 0;
    while (s < wf->sensor_count && wf->sensors[s].id != reading->sensor_id)
      ++s;
    if (s == wf->sensor_count || reading->beam < 0 || reading->beam >= wf->sensors[s].beams) {
      return 2;
    }
    if (isnan(reading->range))
      return 3;
    wf->ranges[wf->sensors[s].first_ray + reading->beam] = reading->range;
  }

  /* Distance to the wall: for each right-side echo, the lateral offset it implies if the wall
   * is parallel to the robot. That is exact for a parallel wall and too small otherwise, so the
   * smallest is safe. */
  for (int32_t i = 0; i < wf->ray_count; ++i) {
    const Ray* r = &wf->rays[i];
    if (on_right_side(r) && wf->ranges[i] < r->max_range) {
      const double lateral = -(r->y + wf->ranges[i] * sin(nearest_in_cone(r, -WF_PI / 2)));
      if (lateral < side)
        side = lateral;
    }
  }
  /* The wall's angle (positive when it closes in ahead) from the line through two echoes, one
   * ahead of and one behind the perpendicular; it also gives the distance, exactly. */
  if (wf->ahead_ray >= 0 && wf->ranges[wf->ahead_ray] < wf->rays[wf->ahead_ray].max_range &&
      wf->ranges[wf->behind_ray] < wf->rays[wf->behind_ray].max_range) {
    const Ray* a = &wf->rays[wf->ahead_ray];
    const Ray* b = &wf->rays[wf->behind_ray];
    const double ua = nearest_in_cone(a, -WF_PI / 2), ub = nearest_in_cone(b, -WF_PI / 2);
    const double ax = a->x + wf->ranges[wf->ahead_ray] * cos(ua);
    const double ay = a->y + wf->ranges[wf->ahead_ray] * sin(ua);
    const double bx = b->x + wf->ranges[wf->behind_ray] * cos(ub);
    const double by = b->y + wf->ranges[wf->behind_ray] * sin(ub);
    if (ax - bx > 1e-6) {
      const double angle = atan2(ay - by, ax - bx);
      const double to_line = -(cos(angle) * by - sin(angle) * bx);
      if (fabs(angle) < WF_PI / 3 && to_line > 0) {
        alpha = angle;
        if (to_line < side)
          side = to_line;
      }
    }
  }

  if (side < HUGE_VAL) {
    /* Too far: aim at the wall (alpha_wanted > 0); too close: aim away. Turning left lowers
     * alpha, so the curvature is proportional to alpha - alpha_wanted. */
    const double wanted =
        clamp(atan((side - wf->distance) / wf->approach_length), -WF_PI / 4, WF_PI / 4);
    curvature = (alpha - wanted) / wf->heading_length;
  } else {
    curvature = -1 / (wf->distance + wf->half_width);
  }

  front = clearance(wf, 0.0);
  rear = clearance(wf, WF_PI);
  speed = wf->cruise;
  if (front < wf->front_turn) {
    const double closeness = (wf->front_turn - front) / (wf->front_turn - wf->front_stop);
    const double away = wf->max_curvature * clamp(closeness, 0, 1);
    if (away > curvature)
      curvature = away;
    speed *= clamp(1 - closeness, 0.25, 1);
  }
  curvature = clamp(curvature, -wf->max_curvature, wf->max_curvature);
  speed *= 1 - 0.5 * fabs(curvature) / wf->max_curvature;

  /* Back out once blocked, until there is room to turn again: hysteresis, so the robot does
   * not rock between forward and reverse every cycle. */
  if (front <= wf->front_stop) {
    wf->backing_up = 1;
  } else if (front >= (wf->front_stop + wf->front_turn) / 2) {
    wf->backing_up = 0;
  }

  if (wf->kinematics == SR3_ACKERMANN) {
    if (wf->backing_up) {
      /* Reversing with the wheels turned right swings the nose left, away from both walls. */
      command->speed = rear > wf->front_stop ? -wf->cruise / 2 : 0.0;
      command->turn = -wf->max_turn;
    } else {
      command->speed = speed;
      command->turn = clamp(atan(curvature * wf->wheelbase), -wf->max_turn, wf->max_turn);
    }
  } else {
    if (wf->backing_up) {
      command->speed = 0.0;
      command->turn = wf->max_turn; /* turn left on the spot */
    } else {
      command->speed = speed;
      command->turn = clamp(curvature * speed, -wf->max_turn, wf->max_turn);
    }
  }
  return 0;
}

void sr3_controller_destroy(void* controller) {
  destroy(controller);
}
