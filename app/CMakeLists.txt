find_package(CLI11 2 REQUIRED)

# Command-line glue shared by the hycar executable and the tools in tools/.
add_library(hycar_cli STATIC cli_support.cpp)
target_include_directories(hycar_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hycar_cli PUBLIC hycar::hycar hycar_experiment simrob3d CLI11::CLI11)

add_executable(hycar_app main.cpp localize_command.cpp plan_command.cpp reproduce_command.cpp
               score_command.cpp live_view.cpp)
# Not the window: the live view and the 3-D video are loaded from lib/libsimrob3d_view.so when
# asked for (simrob3d/view_module.h), so that every other command starts without a display stack.
target_link_libraries(hycar_app PRIVATE hycar_cli)
add_dependencies(hycar_app simrob3d_view)
set_target_properties(hycar_app PROPERTIES OUTPUT_NAME hycar)
