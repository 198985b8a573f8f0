#pragma once

namespace hycar::maps {
struct Environment;
}

namespace simrob3d {

class World;
struct Scenario;

// The world a scenario's robot drives in: walls from its 3-D model, its world blueprint or the
// map itself (`env`, built from [world] map), then the obstacles, their events and the robot at
// its start pose. The simulator builds every run's world so, and a replay its own again.
void build_world(World& world, const Scenario& scenario, const hycar::maps::Environment& env);

}  // namespace simrob3d
