// ODE's process-wide set-up: initialised once, its error, debug and message
// handlers routed to HopSim's reporting. Holds no simulation state.
#pragma once

namespace hopsim {

void ensure_ode_initialised();

// Messages ODE printed through its handlers since start-up (tests check set-up is silent).
int ode_message_count();

}  // namespace hopsim
