// The real-time API's contract (cycle_status.hpp): one joint layout shared by the law and
// contact stop, bad configuration refused at construction with the field named, wrong sizes
// and non-finite input answered with a status (and nothing written), every status named.
#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <set>
#include <string>

#include "config/hand_config.hpp"
#include "planner_online/contact_detector.hpp"
#include "planner_online/contact_stop.hpp"
#include "planner_online/flexible_joint_law.hpp"
#include "planner_online/invalid_input.hpp"
#include "planner_online/joint_layout.hpp"
#include "support/config_paths.hpp"

using namespace graspd::online;
using graspd::testing::configPath;

namespace {

// A planar finger of n revolute joints about z, 4 cm links, tip 2 cm past the last joint.
FingerModel planarFinger(int n) {
  FingerModel m;
  for (int k = 0; k < n; ++k) m.rows.push_back({0.0, k == 0 ? 0.0 : 0.04, 0.0, 0.0, k, 1.0});
  m.actuated_count = n;
  m.tip = Vector3(0.02, 0.0, 0.0);
  return m;
}

std::string refusal(auto&& construct) {
  try {
    construct();
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "(accepted)";
}

}  // namespace

TEST_CASE("the law and contact stop index the joints of unequal fingers the same way") {
  // Fingers of 3, 2 and 4 joints: finger 1 owns entries 3 and 4, finger 2 entries 5 … 8.
  std::vector<FingerKinematics> fingers{FingerKinematics(planarFinger(3)),
                                        FingerKinematics(planarFinger(2)),
                                        FingerKinematics(planarFinger(4))};
  std::vector<Eigen::VectorXd> stiffness{Eigen::VectorXd::Constant(3, 2.0),
                                         Eigen::VectorXd::Constant(2, 2.0),
                                         Eigen::VectorXd::Constant(4, 2.0)};
  FlexibleJointLaw law(std::move(fingers), std::move(stiffness));
  const std::array<int, 3> counts{3, 2, 4};
  REQUIRE(law.layout() == JointLayout(counts));
  REQUIRE(law.layout().offset(2) == 5);
  REQUIRE(law.layout().jointsOf(1) == 2);

  ContactStopDetector stop({law.layout(), 0.0});
  std::array<double, 9> q{}, theta{};
  // Only finger 1 pushes: 1 N along +y at its tip (x = 0.04 + 0.02 m from its base), so
  // τ = Jᵀf = (0.06, 0.02) N·m and θ − q = τ/K = (0.03, 0.01) rad on entries 3 and 4 alone.
  const std::array<Vector3, 3> forces{Vector3::Zero(), Vector3(0, 1, 0), Vector3::Zero()};
  REQUIRE(law.compute(q, forces, Vector3::Zero(), theta) == CycleStatus::Ok);
  CHECK(theta[3] == Approx(0.03).epsilon(1e-12));
  CHECK(theta[4] == Approx(0.01).epsilon(1e-12));
  for (int j : {0, 1, 2, 5, 6, 7, 8}) CHECK(theta[j] == 0.0);

  // Finger 1 touches: exactly its two entries freeze at this cycle's values.
  const std::array<bool, 3> touching{false, true, false};
  REQUIRE(stop.update(0, 0.0, touching, {}, theta) == CycleStatus::Ok);
  REQUIRE(stop.newlyStopped() == 0b010u);
  std::array<double, 9> later;
  later.fill(0.5);
  REQUIRE(stop.update(1, 0.001, touching, {}, later) == CycleStatus::Ok);
  CHECK(later[3] == Approx(0.03).epsilon(1e-12));
  CHECK(later[4] == Approx(0.01).epsilon(1e-12));
  for (int j : {0, 1, 2, 5, 6, 7, 8}) CHECK(later[j] == 0.5);
  CHECK(stop.newlyStopped() == 0u);
}

TEST_CASE("the hand model's layout is the law's layout") {
  const auto hand = graspd::config::loadHandConfig(configPath("hands/dlr_hit2.yaml"));
  const JointLayout layout = hand.model.jointLayout();
  REQUIRE(layout.fingerCount() == 5);
  REQUIRE(layout.jointCount() == 15);
  for (int f = 0; f < 5; ++f) CHECK(layout.offset(f) == hand.model.jointOffset(f));
}

TEST_CASE("bad real-time configuration is refused at construction, naming the field") {
  CHECK_THAT(refusal([] {
               JointLayout(std::array<int, 9>{1, 1, 1, 1, 1, 1, 1, 1, 1});
             }),
             Catch::StartsWith("joints_per_finger: at most 8 fingers"));
  CHECK_THAT(refusal([] {
               JointLayout(std::array<int, 2>{3, 5});
             }),
             Catch::StartsWith("joints_per_finger[1]: must be 1 … 4 joints, got 5"));
  CHECK_THAT(refusal([] {
               ContactStopDetector({JointLayout(), 0.0});
             }),
             Catch::StartsWith("layout:"));
  const JointLayout one(std::array<int, 1>{3});
  CHECK_THAT(refusal([&] {
               ContactStopDetector({one, -0.1});
             }),
             Catch::StartsWith("torque_residual_threshold:"));
  CHECK_THAT(refusal([&] {
               ContactStopDetector({one, std::nan("")});
             }),
             Catch::StartsWith("torque_residual_threshold:"));
  CHECK_THAT(refusal([] { ContactDetector({25.0, 25.0, 3}); }), Catch::StartsWith("on_load:"));
  CHECK_THAT(refusal([] { ContactDetector({60.0, -1.0, 3}); }), Catch::StartsWith("off_load:"));
  CHECK_THAT(refusal([] {
               ContactDetector({60.0, 25.0, 0});
             }),
             Catch::StartsWith("debounce_frames:"));
  CHECK_THAT(refusal([] { FingerKinematics{FingerModel{}}; }), Catch::StartsWith("rows:"));
  FingerModel bad_source = planarFinger(2);
  bad_source.rows[1].source = 2;
  CHECK_THAT(refusal([&] { FingerKinematics{bad_source}; }), Catch::StartsWith("rows[1].source:"));
  CHECK_THAT(refusal([] {
               FlexibleJointLaw({FingerKinematics(planarFinger(2))},
                                {Eigen::VectorXd::Constant(2, 0.0)});
             }),
             Catch::StartsWith("stiffness[0]: must be finite and > 0"));
  CHECK(refusal([] {
          ContactStopDetector({JointLayout(std::array<int, 1>{3}), 0.0});
        }) == "(accepted)");
}

TEST_CASE("wrong sizes and non-finite input get a status and leave the outputs alone") {
  FlexibleJointLaw law({FingerKinematics(planarFinger(2))}, {Eigen::VectorXd::Constant(2, 2.0)});
  std::array<double, 2> q{0.1, 0.2}, theta{7.0, 7.0};
  const std::array<Vector3, 1> f{Vector3(0, 1, 0)};
  std::array<double, 3> long_q{};
  CHECK(law.compute(long_q, f, Vector3::Zero(), theta) == CycleStatus::WrongSize);
  std::array<double, 1> short_torques{};
  CHECK(law.compute(q, f, Vector3::Zero(), theta, short_torques) == CycleStatus::WrongSize);
  q[1] = HUGE_VAL;
  CHECK(law.compute(q, f, Vector3::Zero(), theta) == CycleStatus::NonFiniteInput);
  CHECK(theta == std::array<double, 2>{7.0, 7.0});

  ContactStopDetector stop({JointLayout(std::array<int, 2>{2, 2}), 0.0});
  std::array<bool, 3> three_flags{true, true, true};
  std::array<double, 4> command{1, 2, 3, 4};
  CHECK(stop.update(0, 0.0, three_flags, {}, command) == CycleStatus::WrongSize);
  CHECK(stop.newlyStopped() == 0u);
  CHECK_FALSE(stop.stopped(0));

  FingerKinematics chain(planarFinger(2));
  const std::array<double, 1> one{0.3};
  CHECK(chain.update(one) == CycleStatus::WrongSize);
}

TEST_CASE("every real-time status and cause has its own name") {
  std::set<std::string> names;
  for (CycleStatus s : {CycleStatus::Ok, CycleStatus::WrongSize, CycleStatus::NonFiniteInput})
    names.insert(std::string(toString(s)));
  for (auto c : {ContactStopDetector::Cause::None, ContactStopDetector::Cause::Tactile,
                 ContactStopDetector::Cause::TorqueResidual})
    names.insert(std::string(toString(c)));
  CHECK(names.size() == 6);
  CHECK(names.count("unknown") == 0);
}
