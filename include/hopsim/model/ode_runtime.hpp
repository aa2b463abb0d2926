// ODE's process-wide set-up: initialised once, its error, debug and message
// handlers routed to HopSim's reporting. Holds no simulation state.
#pragma once

#include <stdexcept>

namespace hopsim {

// ODE reported an error or a failed internal check (dError, dDebug). ODE
// aborts the process when such a handler returns, so the handler throws this
// instead; the world that raised it must not be stepped again. Simulation
// ends the run as a fall with this message as the reason.
struct OdeError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

void ensure_ode_initialised();

// Messages (warnings) ODE printed through its handler since start-up (tests check set-up is silent).
int ode_message_count();

}  // namespace hopsim
