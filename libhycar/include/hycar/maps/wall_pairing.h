#pragma once

#include <mrpt/math/TSegment2D.h>

#include <functional>
#include <utility>

#include "hycar/maps/segment_grid.h"

namespace hycar::maps {

// The stretch of s, as parameters along it in [0, length], that t runs beside at a distance of
// at most `gap`, within 3 degrees of parallel: empty when t is not parallel, too far, or on the
// same line. The two faces of a double-line wall run so beside each other.
std::pair<double, double> beside(const mrpt::math::TSegment2D& s, const mrpt::math::TSegment2D& t,
                                 double gap);

// Length of segment i of the grid that other segments `counts` accepts run beside: the union of
// their stretches.
double paired_length(const SegmentGrid& grid, std::size_t i, double gap,
                     const std::function<bool(std::size_t)>& counts);

}  // namespace hycar::maps
