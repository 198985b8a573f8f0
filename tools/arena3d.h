#pragma once

#include <filesystem>

// The 3-D test arena (maps/arena3d.obj) and the robot's map of it (maps/arena3d.dxf), from one
// layout, written by hycar-make-maps.
void write_arena3d(const std::filesystem::path& dir);
