# One run: simulation loop, fall detection, observers (telemetry, statistics, summary, scene).
hopsim_library(hopsim_run SOURCES simulation.cpp run.cpp run_statistics.cpp telemetry.cpp summary.cpp robot_scene.cpp
  LINK hopsim_model hopsim_estimate hopsim_control)
