// Start poses and the naive closing posture; see closing_posture.hpp.
#include "planner/closing_posture.hpp"

#include <cmath>
#include <numbers>
#include <random>

namespace graspd::planner {

namespace {

Eigen::VectorXd midRange(const HandModel& hand, int f) {
  return 0.5 * (hand.lower[f] + hand.upper[f]);
}

// The posture vector's joint part with finger f at parameter s of its closing path.
Eigen::VectorXd closingJoints(const HandModel& hand, int f, double s) {
  Eigen::VectorXd q = hand.lower[f] + s * (hand.upper[f] - hand.lower[f]);
  if (hand.abduction_joint >= 0 && hand.abduction_joint < q.size())
    q[hand.abduction_joint] = midRange(hand, f)[hand.abduction_joint];
  return q;
}

}  // namespace

Vector3 graspCentre(const HandModel& hand) {
  Vector3 sum = Vector3::Zero();
  for (int f = 0; f < hand.fingerCount(); ++f) {
    FingerKinematics chain(hand.fingers[f]);
    const Eigen::VectorXd q = midRange(hand, f);
    updateChecked(chain, q);
    sum += chain.tipPosition();
  }
  return sum / hand.fingerCount();
}

Vector3 approachAxis(const HandModel& hand) {
  Vector3 palm = Vector3::Zero();
  for (const FingerModel& m : hand.fingers) palm += m.base.translation();
  palm /= hand.fingerCount();
  const Vector3 axis = graspCentre(hand) - palm;
  return axis.norm() > 1e-9 ? Vector3(axis.normalized()) : Vector3::UnitZ();
}

double handReach(const HandModel& hand) {
  double reach = 0.0;
  for (int f = 0; f < hand.fingerCount(); ++f) {
    FingerKinematics chain(hand.fingers[f]);
    const int n = hand.fingers[f].actuated_count;
    for (int corner = 0; corner < (1 << n); ++corner) {
      Eigen::VectorXd q(n);
      for (int k = 0; k < n; ++k) q[k] = (corner >> k) & 1 ? hand.upper[f][k] : hand.lower[f][k];
      updateChecked(chain, q);
      reach = std::max(reach, chain.tipPosition().norm());
    }
  }
  return reach;
}

std::vector<Eigen::Isometry3d> startWristPoses(const HandModel& hand, int count,
                                               std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> angle(0.0, 2 * std::numbers::pi);
  const Vector3 centre = graspCentre(hand), axis = approachAxis(hand);
  std::vector<Eigen::Isometry3d> poses;
  for (int k = 0; k < count; ++k) {
    Vector3 d(normal(rng), normal(rng), normal(rng));
    d.normalize();
    const double roll = angle(rng);
    const Matrix3 align = Eigen::Quaterniond::FromTwoVectors(axis, d).toRotationMatrix();
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = Eigen::AngleAxisd(roll, d).toRotationMatrix() * align;
    pose.translation() = -pose.linear() * centre;  // grasp centre on the object's origin
    poses.push_back(pose);
  }
  return poses;
}

Eigen::VectorXd closingPosture(HandPosture& posture, const ObjectShape& shape,
                               const Eigen::Isometry3d& wrist) {
  const HandModel& hand = posture.hand();
  Eigen::VectorXd v(posture.variableCount());
  for (int f = 0; f < hand.fingerCount(); ++f)
    v.segment(hand.jointOffset(f), hand.fingers[f].actuated_count) = closingJoints(hand, f, 0.0);
  v.segment<3>(posture.wristIndex()) = wrist.translation();
  v.segment<3>(posture.wristIndex() + 3) = rotationVectorFrom(wrist.linear());

  for (int f = 0; f < hand.fingerCount(); ++f) {
    auto distance_at = [&](double s) {
      v.segment(hand.jointOffset(f), hand.fingers[f].actuated_count) = closingJoints(hand, f, s);
      posture.update(v);
      return shape.signedDistance(posture.tip(f));
    };
    double s_final = 1.0;
    if (distance_at(0.0) <= 0.0) {
      s_final = 0.0;
    } else {
      // March until the tip first reaches the surface, then bisect on the bracket.
      constexpr int kSteps = 64;
      for (int k = 1; k <= kSteps; ++k) {
        const double s = static_cast<double>(k) / kSteps;
        if (distance_at(s) > 0.0) continue;
        double lo = s - 1.0 / kSteps, hi = s;
        for (int it = 0; it < 60; ++it) {
          const double mid = 0.5 * (lo + hi);
          (distance_at(mid) > 0.0 ? lo : hi) = mid;
        }
        s_final = hi;
        break;
      }
    }
    v.segment(hand.jointOffset(f), hand.fingers[f].actuated_count) =
        closingJoints(hand, f, s_final);
  }
  posture.update(v);
  return v;
}

}  // namespace graspd::planner
