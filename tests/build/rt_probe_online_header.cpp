// Build probe (tests/build/CMakeLists.txt): code that links only graspd::planner_online, as
// graspd's control loop does, includes the real-time headers and runs one law cycle. It must
// build.
#include <array>

#include "planner_online/contact_stop.hpp"
#include "planner_online/flexible_joint_law.hpp"
#include "planner_online/tactile_centroid.hpp"

int main() {
  graspd::online::FingerModel model;
  model.rows.push_back({0.0, 0.05, 0.0, 0.0, 0, 1.0});
  model.actuated_count = 1;
  model.tip = graspd::online::Vector3(0.02, 0.0, 0.0);
  graspd::online::FlexibleJointLaw law({graspd::online::FingerKinematics(model)},
                                       {Eigen::VectorXd::Constant(1, 2.0)});
  const std::array<double, 1> q{0.1};
  const std::array<graspd::online::Vector3, 1> f{graspd::online::Vector3(0.0, 1.0, 0.0)};
  std::array<double, 1> theta{};
  const auto status = law.compute(q, f, graspd::online::Vector3::Zero(), theta);
  return status == graspd::online::CycleStatus::Ok ? 0 : 1;
}
