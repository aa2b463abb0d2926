# What every robot executable shares: options, outputs, the run loop.
add_library(hopsim_app STATIC robot_program.cpp listings.cpp)
target_include_directories(hopsim_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hopsim_app PUBLIC hopsim_run hopsim_render hopsim_window CLI11::CLI11)

# One program per robot, named by the robot.kind of the shipped robot files
# (each a registry row, tested): robot_main.cpp built for that row.
file(GLOB robot_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/robots/*.toml)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${robot_files})  # an edited robot.kind reconfigures
set(robot_programs "")
foreach(robot_file IN LISTS robot_files)
  file(STRINGS ${robot_file} kind_line REGEX "^kind *= *\"[a-z0-9_]+\"" LIMIT_COUNT 1)
  string(REGEX REPLACE "^kind *= *\"([a-z0-9_]+)\".*" "\\1" kind "${kind_line}")
  if(kind)
    list(APPEND robot_programs ${kind})
  endif()
endforeach()
list(REMOVE_DUPLICATES robot_programs)
set_property(GLOBAL PROPERTY HOPSIM_ROBOT_PROGRAMS ${robot_programs})  # tests that run every program
foreach(robot IN LISTS robot_programs)
  add_executable(${robot} robot_main.cpp)
  target_compile_definitions(${robot} PRIVATE HOPSIM_ROBOT="${robot}")
  target_link_libraries(${robot} PRIVATE hopsim_app)
endforeach()

add_executable(hopsweep hopsweep.cpp)
target_link_libraries(hopsweep PRIVATE hopsim_study CLI11::CLI11)

add_executable(hopplot hopplot.cpp)
target_link_libraries(hopplot PRIVATE hopsim_run CLI11::CLI11)
