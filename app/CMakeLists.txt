find_package(CLI11 2 REQUIRED)

# Command-line glue of the map tools (tools/) and the hycar program: exit codes, map options,
# the map tool's body. It knows the map layer only: hycar-dxf2grid and hycar-dxf2topo link
# neither the simulator (Box2D, assimp) nor the experiments.
add_library(hycar_map_cli STATIC map_cli.cpp)
target_include_directories(hycar_map_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hycar_map_cli PUBLIC hycar::hycar CLI11::CLI11)

# What only the hycar program adds: every section it understands, for checking whole files.
add_library(hycar_cli STATIC cli_support.cpp)
target_link_libraries(hycar_cli PUBLIC hycar_map_cli hycar_experiment simrob3d)

add_executable(hycar_app main.cpp localize_command.cpp plan_command.cpp reproduce_command.cpp
               score_command.cpp live_view.cpp)
# Not the window: the live view and the 3-D video are loaded from lib/libsimrob3d_view.so when
# asked for (simrob3d/view_module.h), so that every other command starts without a display stack.
target_link_libraries(hycar_app PRIVATE hycar_cli)
add_dependencies(hycar_app simrob3d_view)
set_target_properties(hycar_app PROPERTIES OUTPUT_NAME hycar)
