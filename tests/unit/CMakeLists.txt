hopsim_add_test(unit_tests LABELS unit SOURCES
  filters_test.cpp
  euler_angles_test.cpp
  contact_phase_test.cpp
  raibert_laws_test.cpp
  robot_spec_test.cpp
  simulation_test.cpp
)
