# Core library: specs, filters, estimation, laws, model, simulation, telemetry.
add_library(hopsim_core STATIC
  robot_spec.cpp
  filters.cpp
  euler_angles.cpp
  contact_phase.cpp
  estimator.cpp
  raibert_laws.cpp
  model.cpp
  controller.cpp
  monopod_controller.cpp
  biped_controller.cpp
  leg_state_machine.cpp
  gait.cpp
  virtual_leg.cpp
  quadruped_controller.cpp
  simulation.cpp
  run_statistics.cpp
  telemetry.cpp
  summary.cpp
  robot_scene.cpp
  ode_runtime.cpp
  data_paths.cpp
  atomic_file.cpp
  run.cpp
)
target_include_directories(hopsim_core PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_compile_definitions(hopsim_core PRIVATE HOPSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(hopsim_core PUBLIC PkgConfig::ODE PkgConfig::TOMLPP Threads::Threads)

# Rendering: scene -> pixels -> PNG/MP4. Knows nothing of ODE.
add_library(hopsim_render STATIC
  offscreen_context.cpp
  renderer.cpp
  png_image.cpp
  frame_writer.cpp
  frame_recorder.cpp
)
target_include_directories(hopsim_render PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_compile_definitions(hopsim_render PRIVATE HOPSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# Public headers use C++20 (std::span); zlib for the PNG frame encoder's checksums.
target_compile_features(hopsim_render PUBLIC cxx_std_20)
target_link_libraries(hopsim_render PUBLIC PkgConfig::OSMESA PNG::PNG ZLIB::ZLIB Threads::Threads)

add_subdirectory(apps)
add_subdirectory(tools)
