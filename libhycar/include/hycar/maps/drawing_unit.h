#pragma once

#include <optional>
#include <string>
#include <vector>

namespace hycar::maps {

// The length unit of a drawing's coordinates. Auto is no unit: it asks the reader to find one
// ($INSUNITS, then [dxf] unitless_as, then a guess from the drawing's size).
enum class DrawingUnit { Auto, Mm, Cm, M, Inch, Foot, Dm };

// The spellings of [dxf] units and unitless_as, in the enum's order.
const std::vector<std::string>& drawing_unit_choices();
// "mm", "inch", ...; "auto" for Auto.
const std::string& name_of(DrawingUnit unit);
// "millimetres", "inches", ..., for messages.
const char* plural_name_of(DrawingUnit unit);
// Metres per drawing unit; throws std::logic_error for Auto, which has no size.
double metres_per(DrawingUnit unit);
// The unit a DXF $INSUNITS code names, if it is one of ours (0, unitless, is not).
std::optional<DrawingUnit> unit_for_insunits(int code);

}  // namespace hycar::maps
