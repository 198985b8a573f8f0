/* SimRob3D controller ABI, version 6: the only contract between the simulator (or a real robot)
 * and a controller (paper §3, Get_Sensors / Send_Command).
 *
 * A controller is a shared library exporting the four functions below with C linkage. Each
 * cycle the host hands it one sensor frame (what Get_Sensors returns on the robot) and takes the
 * command it writes (what it passes to Send_Command). The controller never sees ground truth.
 *
 * Rules: all lengths in metres, angles in radians, times in seconds, poses in the robot frame
 * (x forward, y left). Pointers in a frame are valid only during the call. A controller must be
 * deterministic given its seed and the frames it receives: the host's runs are reproducible. */
#ifndef SIMROB3D_CONTROLLER_API_H
#define SIMROB3D_CONTROLLER_API_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define SR3_CONTROLLER_API_VERSION 6u
/* The oldest version a host still loads. Version 2 added SR3_RobotInfo.config at the end of the
 * struct (a version 1 controller never reads it) and sr3_controller_create_v2, through which a
 * controller says why it refuses to start. Version 3 added SR3_RobotInfo.config_file and the
 * optional telemetry entry points, through which a controller reports what it believes. Version 4
 * added the optional sr3_controller_finished, through which it says that its task is over.
 * Version 5 added SR3_RobotInfo.drawn and the optional sr3_controller_drawing, through which it
 * shows what it holds inside (its particles, say) to a host that draws the run. Version 6 added
 * SR3_RobotInfo.max_acceleration at the end of the struct, from which a controller sizes its
 * stopping distance. */
#define SR3_CONTROLLER_API_MIN_VERSION 1u

typedef enum SR3_SensorKind { SR3_SONAR = 1, SR3_INFRARED = 2, SR3_LASER = 3 } SR3_SensorKind;

typedef enum SR3_Kinematics { SR3_DIFFERENTIAL = 1, SR3_ACKERMANN = 2 } SR3_Kinematics;

/* A range sensor as mounted on the robot. A laser scanner is one sensor with `beams` readings
 * spread evenly over `aperture` (first beam at -aperture/2). */
typedef struct SR3_SensorInfo {
  int32_t id;
  int32_t kind;       /* SR3_SensorKind */
  double x, y, theta; /* mounting pose in the robot frame */
  double aperture;    /* cone width (sonar), 0 for a beam, scan width (laser) */
  double min_range, max_range;
  int32_t beams; /* readings per frame: 1, or the laser's beam count */
} SR3_SensorInfo;

typedef struct SR3_RobotInfo {
  uint32_t api_version;       /* SR3_CONTROLLER_API_VERSION of the host */
  int32_t kinematics;         /* SR3_Kinematics */
  double length, width;       /* footprint */
  double wheelbase;           /* Ackermann: axle distance; differential: wheel separation */
  double max_speed, max_turn; /* m/s; rad/s (differential) or rad of steering (Ackermann) */
  double cycle_time;          /* s per cycle */
  uint64_t seed;              /* for any randomness the controller needs */
  int32_t sensor_count;
  const SR3_SensorInfo* sensors;
  const char* parameters; /* the scenario's [controller] parameters line, "" if none */
  /* Version 2: the run's whole effective configuration, as INI text ("" if the host has none),
   * for a controller that reads its own sections from it. */
  const char* config;
  /* Version 3: the file `config` was read from ("" if none); relative paths in `config` are
   * resolved beside it. */
  const char* config_file;
  /* Version 5: nonzero when the host will ask for sr3_controller_drawing (it records a video),
   * so that a controller prepares what that shows only then. */
  int32_t drawn;
  /* Version 6: the largest change of speed per second the drive allows (m/s^2). */
  double max_acceleration;
} SR3_RobotInfo;

typedef struct SR3_Reading {
  int32_t sensor_id;
  int32_t beam; /* 0 for single-beam sensors */
  double range; /* max_range when nothing answered */
} SR3_Reading;

/* Get_Sensors: one cycle's worth. */
typedef struct SR3_SensorFrame {
  uint64_t cycle;
  double time;
  double odom_dx, odom_dy, odom_dtheta; /* encoder odometry since the previous frame, in the
                                           previous robot frame */
  int32_t reading_count;
  const SR3_Reading* readings;
  int32_t bumped; /* the robot touched something since the previous frame */
} SR3_SensorFrame;

/* Send_Command. */
typedef struct SR3_Command {
  double speed; /* m/s along the robot's x axis */
  double turn;  /* differential: angular rate (rad/s); Ackermann: steering angle (rad) */
} SR3_Command;

/* Exported by every controller. Return 0 on success; any other value stops the run with an
 * error that names the controller.
 *
 * Creation: a version 1 controller exports sr3_controller_create. A version 2 controller exports
 * sr3_controller_create_v2 instead: when it refuses to start (returns NULL) it writes why, one
 * line, NUL-terminated, into `error` (at most error_size bytes), and the host reports that. */
uint32_t sr3_controller_api_version(void);
void* sr3_controller_create(const SR3_RobotInfo* robot);
void* sr3_controller_create_v2(const SR3_RobotInfo* robot, char* error, uint32_t error_size);
int sr3_controller_step(void* controller, const SR3_SensorFrame* frame, SR3_Command* command);
void sr3_controller_destroy(void* controller);

/* Optional, version 3: what the controller reports of itself, for the host's run records (its
 * estimate, its state). Each returns a NUL-terminated string the controller owns, valid until its
 * next call. The header names comma-separated columns and does not change after creation; the
 * telemetry gives the last step's cells in that order; the trace gives zero or more lines, each
 * ending in a newline, of what happened inside the controller during the last step. */
const char* sr3_controller_telemetry_header(void* controller);
const char* sr3_controller_telemetry(void* controller);
const char* sr3_controller_trace(void* controller);

/* Optional, version 4: nonzero once the controller has nothing left to do (a mission reached or
 * given up), after the step that finished it. A host may then end the run; one that goes on
 * stepping gets the controller's idea of standing still. */
int32_t sr3_controller_finished(void* controller);

/* Optional, version 5: what the controller would show of itself in a picture of the last step
 * (what it believes beyond its telemetry, such as its particles), in lines of its own making like
 * the trace's. A separate channel because it is large and only for the eye: a host asks for it
 * only after the steps it draws, of a controller created with SR3_RobotInfo.drawn set, and
 * records it in no file as given (what its observers draw of it may be kept: SimRob3D's
 * [run] record_drawing). A NUL-terminated string the controller owns, valid until its next
 * call. */
const char* sr3_controller_drawing(void* controller);

#ifdef __cplusplus
}
#endif

#endif /* SIMROB3D_CONTROLLER_API_H */
