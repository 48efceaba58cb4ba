// Control-loop benchmarks: the flexible-joint law for the 15 joints of the DLR/HIT II (target
// median < 5 µs) and the tactile pipeline for five fingertips — centre of force, debounced
// contact detection, fingertip-node lookup, fingertip contact point in the hand frame (target
// median < 10 µs).
#include <benchmark/benchmark.h>

#include "config/hand_config.hpp"
#include "planner_online/contact_detector.hpp"
#include "planner_online/fingertip_mapping.hpp"
#include "planner_online/flexible_joint_law.hpp"
#include "planner_online/tactile_centroid.hpp"

using namespace graspd::online;

namespace {

const graspd::config::HandConfig& hand() {
  static const auto h =
      graspd::config::loadHandConfig(GRASPD_SOURCE_DIR "/config/hands/dlr_hit2.yaml");
  return h;
}

void BM_FlexibleJointLaw15(benchmark::State& state) {
  std::vector<FingerKinematics> fingers;
  std::vector<Eigen::VectorXd> stiffness;
  for (const FingerModel& m : hand().model.fingers) {
    fingers.emplace_back(m);
    stiffness.push_back(Eigen::Vector3d(hand().joints[0].stiffness, hand().joints[1].stiffness,
                                        hand().joints[2].stiffness));
  }
  FlexibleJointLaw law(std::move(fingers), std::move(stiffness));
  double q[15], theta[15];
  for (int j = 0; j < 15; ++j) q[j] = 0.2 + 0.02 * j;
  Vector3 forces[5];
  for (auto& f : forces) f = Vector3(0.4, -0.3, 1.2);
  for (auto _ : state) {
    const CycleStatus status = law.compute(q, forces, Vector3(0, 0, -9.81), theta);
    benchmark::DoNotOptimize(status);
    benchmark::DoNotOptimize(theta);
    q[0] += 1e-9;
  }
}

void BM_TactilePipeline5(benchmark::State& state) {
  const FingertipMap map(graspd::config::loadFingertipCloud(
      GRASPD_SOURCE_DIR "/config/hands/dlr_hit2_fingertip.json"));
  std::vector<FingerKinematics> fingers;
  for (const FingerModel& m : hand().model.fingers) fingers.emplace_back(m);
  double q[3] = {0.1, 0.5, 0.4};
  for (auto& f : fingers) {
    if (f.update(q) != CycleStatus::Ok) state.SkipWithError("finger kinematics refused q");
  }
  ContactDetector detectors[5];
  std::uint8_t frames[5][16];
  for (int f = 0; f < 5; ++f)
    for (int k = 0; k < 16; ++k) frames[f][k] = static_cast<std::uint8_t>((37 * (k + f)) % 200);
  Vector3 contacts[5];
  bool contact[5];
  for (auto _ : state) {
    for (int f = 0; f < 5; ++f) {
      const CentreOfForce c = centreOfForce(frames[f], 12, TactileGeometry{});
      contact[f] = detectors[f].update(c.load);
      const Vector3 local = map.nodePosition(map.nodeFor(c.x, c.y));
      contacts[f] = fingers[f].point(4, local);  // fingertip frame → hand frame
    }
    benchmark::DoNotOptimize(contacts);
    benchmark::DoNotOptimize(contact);
    frames[0][5] ^= 1;
  }
}

}  // namespace

BENCHMARK(BM_FlexibleJointLaw15);
BENCHMARK(BM_TactilePipeline5);

BENCHMARK_MAIN();
