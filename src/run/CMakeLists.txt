# One run: the robot registry, simulation loop, fall detection, observers (telemetry, statistics, summary, scene).
hopsim_library(hopsim_run SOURCES robot_registry.cpp simulation.cpp run.cpp run_statistics.cpp command_statistics.cpp gait_statistics.cpp terrain_statistics.cpp command_schedule.cpp foothold_map.cpp push.cpp telemetry.cpp summary.cpp robot_scene.cpp
  LINK hopsim_model hopsim_estimate hopsim_control)
