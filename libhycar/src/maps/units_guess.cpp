#include "hycar/maps/units_guess.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace hycar::maps {
namespace {

constexpr double kMinBuilding = 3.0, kMaxBuilding = 300.0;  // m across
constexpr double kMinDoor = 0.6, kMaxDoor = 1.2;            // m wide
constexpr DrawingUnit kCandidates[] = {DrawingUnit::Mm, DrawingUnit::Cm, DrawingUnit::M,
                                       DrawingUnit::Inch, DrawingUnit::Foot};

struct Reading {
  DrawingUnit unit;
  int doors;          // openings of door width in this unit
  double off_middle;  // |log(extent / 30 m)|
};

std::string format(const char* fmt, double a, double b) {
  char buf[96];
  std::snprintf(buf, sizeof buf, fmt, a, b);
  return buf;
}

Reading read_as(DrawingUnit unit, const UnitsEvidence& e) {
  const double k = metres_per(unit);
  const auto doors = std::count_if(e.openings.begin(), e.openings.end(), [k](double w) {
    return w * k >= kMinDoor && w * k <= kMaxDoor;
  });
  const double across = std::max(e.width, e.height) * k;
  return {unit, static_cast<int>(doors),
          std::abs(std::log(across / std::sqrt(kMinBuilding * kMaxBuilding)))};
}

bool better(const Reading& a, const Reading& b) {
  return a.doors != b.doors ? a.doors > b.doors : a.off_middle < b.off_middle;
}

}  // namespace

std::optional<UnitsGuess> guess_units(const UnitsEvidence& e) {
  std::vector<Reading> plausible;
  for (DrawingUnit u : kCandidates) {
    const double across = std::max(e.width, e.height) * metres_per(u);
    if (across >= kMinBuilding && across <= kMaxBuilding)
      plausible.push_back(read_as(u, e));
  }
  if (plausible.empty())
    return std::nullopt;
  std::sort(plausible.begin(), plausible.end(), better);
  const Reading& best = plausible.front();
  const double k = metres_per(best.unit);
  std::string reason = format("extent %.6g x %.6g units, ", e.width, e.height) + "read as " +
                       plural_name_of(best.unit) +
                       format(" (%.3g x %.3g m)", e.width * k, e.height * k);
  if (plausible.size() == 1) {
    reason += ", the only unit giving a building 3-300 m across";
  } else if (best.doors > plausible[1].doors) {
    reason += "; " + std::to_string(best.doors) + " of " + std::to_string(e.openings.size()) +
              " door openings are then 0.6-1.2 m wide";
  } else {
    reason += "; the size nearest a typical building, as no door openings decide";
  }
  return UnitsGuess{best.unit, reason};
}

}  // namespace hycar::maps
