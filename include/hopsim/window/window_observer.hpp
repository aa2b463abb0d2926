// A live run seen through the window: each step's state goes to the
// session with the overlay's figures; the session's answer (go on, restart,
// quit) is kept for the run loop to read between steps.
#pragma once

#include "hopsim/run/simulation.hpp"
#include "hopsim/window/window_session.hpp"

namespace hopsim {

// The overlay's figures of a simulation's current state.
RunStatus run_status(const Simulation& sim);

class WindowObserver final : public StepObserver {
 public:
  WindowObserver(WindowSession& session, const RobotSpec& spec);
  void on_step(const Simulation& sim) override;
  WindowVerdict verdict() const { return verdict_; }
  bool stop_requested() const { return verdict_ != WindowVerdict::Continue; }

 private:
  WindowSession& session_;
  const RobotSpec& spec_;
  WindowVerdict verdict_ = WindowVerdict::Continue;
};

}  // namespace hopsim
