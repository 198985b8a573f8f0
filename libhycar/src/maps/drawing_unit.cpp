#include "hycar/maps/drawing_unit.h"

#include <stdexcept>

namespace hycar::maps {

const std::vector<std::string>& drawing_unit_choices() {
  static const std::vector<std::string> choices{"auto", "mm", "cm", "m", "inch", "foot", "dm"};
  return choices;
}

const std::string& name_of(DrawingUnit unit) {
  return drawing_unit_choices().at(static_cast<std::size_t>(unit));
}

const char* plural_name_of(DrawingUnit unit) {
  switch (unit) {
    case DrawingUnit::Mm:
      return "millimetres";
    case DrawingUnit::Cm:
      return "centimetres";
    case DrawingUnit::M:
      return "metres";
    case DrawingUnit::Inch:
      return "inches";
    case DrawingUnit::Foot:
      return "feet";
    case DrawingUnit::Dm:
      return "decimetres";
    case DrawingUnit::Auto:
      break;
  }
  return "units to be found";
}

double metres_per(DrawingUnit unit) {
  switch (unit) {
    case DrawingUnit::Mm:
      return 0.001;
    case DrawingUnit::Cm:
      return 0.01;
    case DrawingUnit::M:
      return 1.0;
    case DrawingUnit::Inch:
      return 0.0254;
    case DrawingUnit::Foot:
      return 0.3048;
    case DrawingUnit::Dm:
      return 0.1;
    case DrawingUnit::Auto:
      break;
  }
  throw std::logic_error("metres_per: the drawing's unit is not known yet");
}

std::optional<DrawingUnit> unit_for_insunits(int code) {
  switch (code) {
    case 1:
      return DrawingUnit::Inch;
    case 2:
      return DrawingUnit::Foot;
    case 4:
      return DrawingUnit::Mm;
    case 5:
      return DrawingUnit::Cm;
    case 6:
      return DrawingUnit::M;
    case 14:
      return DrawingUnit::Dm;
    default:
      return std::nullopt;
  }
}

}  // namespace hycar::maps
