# lib/libsimrob3d_view.so: the 3-D video, the live window and the replay, loaded by
# simrob3d::view_module() only when one is asked for. The programs do not link it, so batch runs
# never load a display stack.
add_library(simrob3d_view MODULE view_module_entry.cpp)
target_link_libraries(simrob3d_view PRIVATE simrob3d_window)
set_target_properties(simrob3d_view PROPERTIES PREFIX "lib")
target_include_directories(simrob3d_view SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
