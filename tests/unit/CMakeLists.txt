# Unit tests mirror the sources: tests/unit/<layer>/<file>_test.cpp tests src/<layer>/<file>.cpp.
# One executable per layer.
hopsim_add_test(unit_core LABELS unit core SOURCES
  core/filters_test.cpp core/euler_angles_test.cpp core/contact_phase_test.cpp core/geometry_test.cpp)
hopsim_add_test(unit_spec LABELS unit spec SOURCES spec/robot_spec_test.cpp spec/robot_kind_test.cpp spec/gait_test.cpp)
hopsim_add_test(unit_terrain LABELS unit terrain SOURCES terrain/terrain_test.cpp terrain/terrain_file_test.cpp)
hopsim_add_test(unit_estimate LABELS unit estimate SOURCES estimate/estimator_test.cpp estimate/foothold_plane_test.cpp)
hopsim_add_test(unit_control LABELS unit control SOURCES
  control/raibert_laws_test.cpp control/leg_state_machine_test.cpp control/virtual_leg_test.cpp
  control/monopod_controller_test.cpp control/biped_controller_test.cpp control/quadruped_controller_test.cpp
  control/controller_test.cpp control/speed_loop_test.cpp control/command_guidance_test.cpp control/foothold_planner_test.cpp
  control/foothold_guide_test.cpp control/pronk_laws_test.cpp control/ground_adaptation_test.cpp)
hopsim_add_test(unit_model LABELS unit model SOURCES model/ode_runtime_test.cpp model/model_bodies_test.cpp
  model/model_test.cpp)
hopsim_add_test(unit_run LABELS unit run SOURCES run/simulation_test.cpp run/summary_test.cpp run/robot_scene_test.cpp
  run/robot_registry_test.cpp run/run_statistics_test.cpp run/telemetry_test.cpp run/run_test.cpp
  run/command_schedule_test.cpp run/command_statistics_test.cpp run/gait_statistics_test.cpp run/push_test.cpp run/terrain_run_test.cpp
  run/foothold_map_test.cpp)
get_property(robot_programs GLOBAL PROPERTY HOPSIM_ROBOT_PROGRAMS)
add_dependencies(unit_run ${robot_programs})  # the registry test finds each row's program
hopsim_add_test(unit_io LABELS unit io SOURCES io/atomic_file_test.cpp io/data_paths_test.cpp io/gnuplot_test.cpp
  io/number_format_test.cpp
  io/toml_schema_test.cpp)
hopsim_add_test(unit_render LABELS unit render SOURCES
  render/camera_test.cpp render/shape_mesh_test.cpp render/sky_and_ground_test.cpp render/textures_test.cpp
  render/png_image_test.cpp render/png_encoder_test.cpp render/terrain_mesh_test.cpp
  LIBRARIES hopsim_render ZLIB::ZLIB)
hopsim_add_test(unit_study LABELS unit study SOURCES
  study/case_run_test.cpp study/summary_serialization_test.cpp study/worker_pool_test.cpp study/study_csv_test.cpp
  study/study_table_test.cpp study/study_report_test.cpp study/study_runner_test.cpp study/shard_merge_test.cpp
  study/study_measures_test.cpp study/study_test.cpp
  LIBRARIES hopsim_study)
target_include_directories(unit_study PRIVATE ${PROJECT_SOURCE_DIR}/tests/study)
hopsim_add_test(unit_window LABELS unit window SOURCES
  window/camera_control_test.cpp window/window_keys_test.cpp window/realtime_pacer_test.cpp
  window/window_overlay_test.cpp window/command_keys_test.cpp
  LIBRARIES hopsim_window)
