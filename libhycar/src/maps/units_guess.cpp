#include "hycar/maps/units_guess.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace hycar::maps {
namespace {

constexpr double kMinBuilding = 3.0, kMaxBuilding = 300.0;  // m across
constexpr double kMinDoor = 0.6, kMaxDoor = 1.2;            // m wide
constexpr DrawingUnit kCandidates[] = {DrawingUnit::Mm, DrawingUnit::Cm,   DrawingUnit::Dm,
                                       DrawingUnit::M,  DrawingUnit::Inch, DrawingUnit::Foot};
constexpr double kMaxSheet = 1000.0;  // m across: several floors of a building side by side
// A header whose unit makes the walls smaller than this is wrong whatever else holds. A large
// extent is no such evidence: one stray line makes any drawing kilometres wide.
constexpr double kAbsurdSmall = 1.0;
constexpr int kMinDoors = 10;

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

double across(DrawingUnit unit, const UnitsEvidence& e) {
  return std::max(e.width, e.height) * metres_per(unit);
}

}  // namespace

std::optional<UnitsGuess> overrule_header(DrawingUnit header, const UnitsEvidence& e) {
  const Reading declared = read_as(header, e);
  const double m = across(header, e);
  std::optional<Reading> best;
  for (DrawingUnit u : kCandidates) {
    const double size = across(u, e);
    if (u == header || size < kMinBuilding || size > kMaxSheet)
      continue;
    const Reading r = read_as(u, e);
    if (!best || better(r, *best))
      best = r;
  }
  if (!best)
    return std::nullopt;
  const bool absurd = m < kAbsurdSmall;
  // A small arena (the Trinity arena is 2.5 m across, its doors 24 cm) is what its header says;
  // only many doors, all of them door-wide in another unit and none in the header's, overrule a
  // header that makes a place of any size at all.
  const bool doors_say = best->doors >= kMinDoors && declared.doors == 0 &&
                         5 * static_cast<std::size_t>(best->doors) >= 4 * e.openings.size();
  if (!absurd && !doors_say)
    return std::nullopt;
  const double k = metres_per(best->unit);
  std::string reason = "the header says " + std::string(plural_name_of(header)) +
                       format(", which makes the walls %.3g m across", m, 0.0) + " and " +
                       std::to_string(declared.doors) + " of " + std::to_string(e.openings.size()) +
                       " door openings 0.6-1.2 m wide; read as " + plural_name_of(best->unit) +
                       format(" (%.3g x %.3g m)", e.width * k, e.height * k);
  if (best->doors > 0)
    reason += ", under which " + std::to_string(best->doors) + " are";
  return UnitsGuess{best->unit, reason};
}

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
