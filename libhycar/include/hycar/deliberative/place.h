#pragma once

#include <mrpt/math/TPoint2D.h>

#include <optional>
#include <string>

#include "hycar/core/input_error.h"

namespace hycar::deliberative {

class ObstacleOverlay;
class PlanningMap;

// Where a user wants the robot to start or go, given as a point or as a label of the semantic
// map ("Room 3", as the paper's user says "move from Office H to Room O"). Every function that
// can refuse throws one InputError at `where`, naming the nearest usable point or label.

// "X,Y" or "X Y" (metres), or nothing when the text is no point at all.
std::optional<mrpt::math::TPoint2D> parse_point(const std::string& text);

// The point itself when the robot can stand there; otherwise an error saying whether it lies
// outside the map, in a wall, nearer a wall than the robot radius or on an overlay obstacle,
// with the nearest free point. `what` names it in the message ("start", "goal 3").
mrpt::math::TPoint2D check_place(const PlanningMap& map, const ObstacleOverlay* overlay,
                                 const mrpt::math::TPoint2D& p, const InputLocation& where,
                                 const std::string& what);

// The free point of the labelled room farthest from its walls (ties: the lowest cell). Labels
// match exactly, else ignoring case.
mrpt::math::TPoint2D label_place(const PlanningMap& map, const ObstacleOverlay* overlay,
                                 const std::string& label, const InputLocation& where);

// A point (checked) or a label; a text that starts like a number but is no point is refused as
// a malformed point rather than looked up as a label.
mrpt::math::TPoint2D resolve_place(const PlanningMap& map, const ObstacleOverlay* overlay,
                                   const std::string& text, const InputLocation& where,
                                   const std::string& what);

// The centre of the passable cell nearest to p, if any cell is passable.
std::optional<mrpt::math::TPoint2D> nearest_passable(const PlanningMap& map,
                                                     const ObstacleOverlay* overlay,
                                                     const mrpt::math::TPoint2D& p);

}  // namespace hycar::deliberative
