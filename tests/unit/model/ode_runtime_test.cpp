// ODE's handlers: an error or a failed internal check becomes an OdeError
// carrying ODE's words (ODE would abort the process if a handler returned);
// a message is a warning that returns.
#include "hopsim/model/ode_runtime.hpp"

#include <gtest/gtest.h>
#include <ode/ode.h>

#include <string>

namespace hopsim {
namespace {

std::string thrown_by(void (*raise)()) {
  try {
    raise();
  } catch (const OdeError& e) {
    return e.what();
  }
  return "";
}

TEST(OdeRuntime, ErrorsAndFailedChecksThrowWithODEsWords) {
  ensure_ode_initialised();
  EXPECT_EQ(thrown_by([] { dError(7, "bad %s %d", "thing", 3); }), "ODE error 7: bad thing 3");
  EXPECT_EQ(thrown_by([] { dDebug(1, "assertion \"%s\" failed", "x > 0"); }),
            "ODE internal check failed, 1: assertion \"x > 0\" failed");
}

TEST(OdeRuntime, MessagesAreWarningsThatReturn) {
  ensure_ode_initialised();
  const int before = ode_message_count();
  dMessage(3, "LCP internal error, s <= 0 (s=%g)", -1.0);
  EXPECT_EQ(ode_message_count(), before + 1);
}

}  // namespace
}  // namespace hopsim
