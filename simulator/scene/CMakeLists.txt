# The run's 3-D scene (MRPT's opengl Scene) and what renders it offscreen: the 3-D video. It knows
# the simulator's world and cycles, never the controller behind them; no window, no display.
find_package(mrpt-opengl REQUIRED)

file(GLOB scene_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(simrob3d_scene ${scene_sources})
target_include_directories(simrob3d_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(simrob3d_scene PUBLIC simrob3d mrpt::opengl PRIVATE ${OpenCV_LIBS})
target_include_directories(simrob3d_scene SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
