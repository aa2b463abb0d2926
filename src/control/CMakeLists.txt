# Pure laws and the controllers that apply them to an estimate.
hopsim_library(hopsim_control SOURCES raibert_laws.cpp virtual_leg.cpp leg_state_machine.cpp controller.cpp command_guidance.cpp speed_loop.cpp foothold_planner.cpp foothold_guide.cpp pronk_laws.cpp ground_adaptation.cpp
  monopod_controller.cpp biped_controller.cpp quadruped_controller.cpp LINK hopsim_spec)
