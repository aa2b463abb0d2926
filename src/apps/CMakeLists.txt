# What every robot executable shares: options, outputs, the run loop.
add_library(hopsim_app STATIC robot_program.cpp listings.cpp)
target_include_directories(hopsim_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hopsim_app PUBLIC hopsim_run hopsim_render CLI11::CLI11)

add_executable(monopod monopod.cpp)
target_link_libraries(monopod PRIVATE hopsim_app)

add_executable(biped biped.cpp)
target_link_libraries(biped PRIVATE hopsim_app)

add_executable(quadruped quadruped.cpp)
target_link_libraries(quadruped PRIVATE hopsim_app)

add_executable(hopsweep hopsweep.cpp)
target_link_libraries(hopsweep PRIVATE hopsim_study CLI11::CLI11)
