#pragma once

#include "hycar/maps/dxf_writer.h"

// maps/office.dxf: a large office floor drawn the way CAD plans really arrive (double-line
// walls, door swings on the wall layer, blocks, hatches, joints that do not quite meet).
hycar::maps::DxfWriter make_office_map();
