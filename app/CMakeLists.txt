find_package(CLI11 2 REQUIRED)

# Command-line glue shared by the hycar executable and the tools in tools/.
add_library(hycar_cli STATIC cli_support.cpp)
target_include_directories(hycar_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hycar_cli PUBLIC hycar::hycar hycar_experiment simrob3d CLI11::CLI11)

add_executable(hycar_app main.cpp localize_command.cpp plan_command.cpp reproduce_command.cpp
               score_command.cpp live_view.cpp)
target_link_libraries(hycar_app PRIVATE hycar_cli simrob3d_window)
set_target_properties(hycar_app PROPERTIES OUTPUT_NAME hycar)
