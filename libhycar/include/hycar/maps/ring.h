#pragma once

#include <mrpt/math/TPoint2D.h>

#include <vector>

namespace hycar::maps {

// A closed chain of points, the last joined to the first, as the outlines of a drawing are.
using Ring = std::vector<mrpt::math::TPoint2D>;

enum class RingSide { Inside, On, Outside };

// Where p lies: on the ring when within `tol` of it, else inside or outside by the even-odd rule.
RingSide side_of(const Ring& ring, const mrpt::math::TPoint2D& p, double tol);

double ring_area(const Ring& ring);       // unsigned
double ring_perimeter(const Ring& ring);  // the closing edge included

}  // namespace hycar::maps
