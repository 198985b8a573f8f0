# The live window on a run (hycar run --view): MRPT's CDisplayWindowGUI over the run's 3-D scene.
# Only the command-line program links it: batch runs never open a window or link a display.
find_package(mrpt-gui REQUIRED)

file(GLOB window_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(simrob3d_window ${window_sources})
target_include_directories(simrob3d_window PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(simrob3d_window PUBLIC simrob3d_scene mrpt::gui)
