// CommandLimiter: the joint limits are the last word on every command. A property test over
// random measured positions (inside and far outside the limits, NaN), previous commands and
// desired ones; the expected command is derived independently: where the joint limits, the
// torque window and the speed step overlap, the command is the desired one projected onto
// that overlap (max of the lower bounds, min of the upper ones).
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include <catch2/catch.hpp>

#include "control/command_limiter.hpp"

namespace {

using graspd::control::CommandLimiter;
using graspd::control::CommandLimits;
using graspd::control::JointArray;
using graspd::control::LimiterInput;

constexpr double kDt = 1e-3;

// Three joints of the DLR/HIT II file: abduction ±15°, flexion 5…85° and 5…65°.
CommandLimits threeJoints() {
  CommandLimits l;
  l.joints = 3;
  const double deg = M_PI / 180.0;
  l.lower = {-15 * deg, 5 * deg, 5 * deg};
  l.upper = {15 * deg, 85 * deg, 65 * deg};
  l.stiffness = {2.0, 2.0, 1.5};
  l.torque_limit = {1.0, 1.0, 0.5};
  l.motor_speed = 60 * deg;
  l.torque_margin = 0.9;
  return l;
}

}  // namespace

TEST_CASE("The joint limits are the last word: no command leaves them, whatever q, the previous and the desired command", "[control][limiter]") {
  const CommandLimits limits = threeJoints();
  const CommandLimiter limiter(limits);
  std::mt19937 rng(2026);
  std::uniform_real_distribution<double> anywhere(-4.0, 4.0);  // beyond the int16 extremes ±3.2767 rad
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int checked_projection = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    JointArray q{}, previous{}, desired{};
    for (int j = 0; j < 3; ++j) {
      const double span = limits.upper[j] - limits.lower[j];
      q[j] = unit(rng) < 0.5 ? limits.lower[j] + span * unit(rng) : anywhere(rng);
      previous[j] = limits.lower[j] + span * unit(rng);  // every previous command came through here
      desired[j] = unit(rng) < 0.5 ? previous[j] + 0.1 * (unit(rng) - 0.5) : anywhere(rng);
    }
    const bool inject_nan = trial % 10 == 0;
    if (inject_nan) (trial % 20 == 0 ? q : desired)[static_cast<std::size_t>(trial % 3)] = std::numeric_limits<double>::quiet_NaN();
    JointArray out = desired;
    const auto report = limiter.apply(std::span<const double>(q.data(), 3), std::span<const double>(previous.data(), 3),
                                      std::span<double>(out.data(), 3), kDt);
    CHECK(report.invalid_input == inject_nan);
    for (int j = 0; j < 3; ++j) {
      INFO("trial " << trial << " joint " << j << " q " << q[j] << " previous " << previous[j] << " desired " << desired[j]);
      REQUIRE(std::isfinite(out[j]));
      REQUIRE(out[j] >= limits.lower[j]);
      REQUIRE(out[j] <= limits.upper[j]);
      REQUIRE(std::abs(out[j] - previous[j]) <= limits.motor_speed * kDt + 1e-15);
      if (inject_nan) {
        CHECK(out[j] == previous[j]);  // no command from a NaN: the previous one stays
        continue;
      }
      // The overlap of the three intervals; where it is not empty the command is the projection.
      const double window = limits.torque_margin * limits.torque_limit[j] / limits.stiffness[j];
      const double step = limits.motor_speed * kDt;
      const double lo = std::max({limits.lower[j], q[j] - window, previous[j] - step});
      const double hi = std::min({limits.upper[j], q[j] + window, previous[j] + step});
      if (lo <= hi) {
        CHECK(out[j] == Approx(std::clamp(desired[j], lo, hi)).margin(1e-15));
        ++checked_projection;
      }
    }
  }
  CHECK(checked_projection > 10000);  // the oracle was exercised, not only the limits
}

TEST_CASE("A NaN in the limiter's inputs is reported with the input and the joint, never passed on", "[control][limiter]") {
  const CommandLimiter limiter(threeJoints());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  JointArray q{0.0, 0.5, 0.5}, previous{0.0, 0.5, 0.5}, desired{0.0, 0.5, 0.5};
  struct Case { JointArray* where; int joint; double value; LimiterInput input; };
  for (const Case& c : {Case{&q, 1, nan, LimiterInput::MeasuredPosition}, Case{&previous, 2, inf, LimiterInput::PreviousCommand},
                        Case{&desired, 0, -inf, LimiterInput::DesiredCommand}}) {
    JointArray qq = q, pp = previous, dd = desired;
    JointArray* target = c.where == &q ? &qq : c.where == &previous ? &pp : &dd;
    (*target)[static_cast<std::size_t>(c.joint)] = c.value;
    const auto report = limiter.apply(std::span<const double>(qq.data(), 3), std::span<const double>(pp.data(), 3),
                                      std::span<double>(dd.data(), 3), kDt);
    CHECK(report.invalid_input);
    CHECK(report.invalid == c.input);
    CHECK(report.invalid_joint == c.joint);
    for (int j = 0; j < 3; ++j) {
      CHECK(std::isfinite(dd[j]));
      CHECK(dd[j] >= threeJoints().lower[j]);
      CHECK(dd[j] <= threeJoints().upper[j]);
    }
  }
}

TEST_CASE("With the measured q at the int16 extremes the command stays at the joint limits", "[control][limiter]") {
  // The hostile hand of the issue: q = (3.2767, −3.2768, 3.2767) rad; the torque window around it
  // lies wholly outside the limits, and the limits win.
  const CommandLimits limits = threeJoints();
  const CommandLimiter limiter(limits);
  JointArray q{3.2767, -3.2768, 3.2767}, previous{limits.upper[0], limits.lower[1], limits.upper[2]};
  for (int cycle = 0; cycle < 5000; ++cycle) {
    JointArray out = q;  // a mode that asks for q itself
    (void)limiter.apply(std::span<const double>(q.data(), 3), std::span<const double>(previous.data(), 3),
                        std::span<double>(out.data(), 3), kDt);
    previous = out;
  }
  CHECK(previous[0] == limits.upper[0]);
  CHECK(previous[1] == limits.lower[1]);
  CHECK(previous[2] == limits.upper[2]);
}
