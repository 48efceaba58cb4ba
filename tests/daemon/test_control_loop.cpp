// graspd's control loop with in-process fake drivers: contact stop per finger, the limits on
// every command, the flexible-joint law checked against finite differences of the kinematics
// and the potential energy, each fault it detects, and no allocation per cycle.
#include <catch2/catch.hpp>

#include "loop_rig.hpp"
#include "planner_online/finger_kinematics.hpp"
#include "support/allocation_guard.hpp"

using graspd::control::HandMode;
using graspd::control::LoopFault;
using graspd::testing::kAbduction;
using graspd::testing::kFlexion;
using graspd::testing::LoopRig;

TEST_CASE("Closing fingers move at their speed and each one freezes on its own tactile contact", "[control]") {
  LoopRig rig;
  rig.cycle();
  // 0.75 rad: inside the torque window q ± 0.9·τ_max/K of every joint (0.3 rad for flexion 2).
  rig.send(HandMode::Close, 0.75, 0.4);
  rig.cycles(100);  // 0.1 s at 0.4 rad/s: 0.04 rad closer
  CHECK(rig.command(4) == Approx(kFlexion + 0.04).margin(1e-9));
  rig.fake_tactile.press(1, 60);  // index: load 16·(60 − 8) = 832 ≫ on_load 60
  rig.cycles(2);                  // debounce: 3 frames in a row
  CHECK_FALSE(rig.snap().fingers[1].stopped);
  rig.cycle();
  REQUIRE(rig.snap().fingers[1].stopped);
  const double frozen = rig.command(4);  // index's first flexion
  rig.cycles(200);
  CHECK(rig.command(4) == frozen);
  CHECK(rig.command(1) > frozen + 0.07);  // the thumb's keeps closing
  CHECK_FALSE(rig.snap().fingers[0].stopped);
  // The thumb reaches its target without contact: reported, not stopped.
  rig.cycles(1000);
  CHECK(rig.snap().fingers[0].reached_target);
  CHECK_FALSE(rig.snap().fingers[1].reached_target);
}

TEST_CASE("A synchronized closing brings every joint to arrive_together at the same moment, then each on at its rate", "[control]") {
  // Flexions from 0.5 rad: the thumb's to meet at 0.70 and go on to 0.75, the index's to meet at
  // 0.52 and go on to 0.64; the other fingers stay. At 0.4 rad/s the thumb, farthest from the
  // meeting posture, sets the pace: both meet after 0.2 / 0.4 = 0.5 s, the index at a tenth of the
  // speed (0.02 of 0.2), which it keeps: its last 0.12 rad take 3 s more, the thumb's 0.05 0.125 s.
  // Synchronized on the targets instead, the index would be at 0.5 + 0.14·0.2/0.25 = 0.612 then.
  LoopRig rig;
  rig.cycle();
  graspd::control::LoopCommand c = rig.send(HandMode::Close, kFlexion, 0.4);
  c.generation = ++rig.generation;
  c.synchronized = c.has_arrive_together = true;
  c.arrive_together = c.target;
  for (int j : {1, 2}) {
    c.arrive_together[static_cast<std::size_t>(j)] = 0.70;
    c.target[static_cast<std::size_t>(j)] = 0.75;
  }
  for (int j : {4, 5}) {
    c.arrive_together[static_cast<std::size_t>(j)] = 0.52;
    c.target[static_cast<std::size_t>(j)] = 0.64;
  }
  rig.send(c);
  rig.cycles(500);
  CHECK(rig.command(1) == Approx(0.70).margin(1e-6));
  CHECK(rig.command(2) == Approx(0.70).margin(1e-6));
  CHECK(rig.command(4) == Approx(0.52).margin(1e-6));
  CHECK(rig.command(5) == Approx(0.52).margin(1e-6));
  CHECK(rig.command(7) == Approx(kFlexion).margin(1e-12));
  rig.cycles(125);
  CHECK(rig.command(1) == Approx(0.75).margin(1e-6));
  CHECK(rig.command(4) == Approx(0.52 + 0.04 * 0.125).margin(1e-6));
  CHECK(rig.snap().fingers[0].reached_target);
  CHECK_FALSE(rig.snap().fingers[1].reached_target);
  rig.cycles(2900);
  CHECK(rig.command(4) == Approx(0.64).margin(1e-6));
  CHECK(rig.snap().fingers[1].reached_target);
}

TEST_CASE("A finger stopped on contact keeps the chosen share of its spring's deflection", "[control]") {
  // θ_frozen = q + r·(θ_cmd − q): the link q stays at kFlexion in the fake hand; the command
  // leads it by 0.04 rad after 0.1 s of closing at 0.4 rad/s, and by 3 cycles more when the
  // third tactile frame in a row stops the finger. The motor then goes there at its speed.
  for (const double r : {0.0, 0.25}) {
    CAPTURE(r);
    graspd::control::ControlLoopSettings settings = LoopRig::defaults();
    settings.stop_kept_deflection = r;
    LoopRig rig(settings);
    rig.cycle();
    rig.send(HandMode::Close, 0.75, 0.4);
    rig.cycles(100);
    REQUIRE(rig.command(4) - kFlexion == Approx(0.04).margin(1e-9));
    rig.fake_tactile.press(1, 60);
    rig.cycles(3);
    REQUIRE(rig.snap().fingers[1].stopped);
    rig.cycles(100);
    CHECK(rig.command(4) == Approx(kFlexion + r * (0.04 + 3 * 0.4e-3)).margin(1e-9));
    CHECK(rig.command(1) > kFlexion + 0.07);  // the thumb's keeps closing
  }
}

TEST_CASE("The first forces of a grasp grow from zero in proportion over the ramp time", "[control]") {
  graspd::control::ControlLoopSettings settings = LoopRig::defaults();
  settings.force_ramp_time = 1.0;  // 1000 cycles
  LoopRig rig(settings);
  auto set = rig.touchAllWithSetpoint(0.05);  // small: the ramp's steps stay below the motor speed limit
  rig.forces.writeFromNonRt(set);
  auto c = rig.send(HandMode::Force);
  c.min_force_task = 1;
  rig.send(c);
  // The links do not move in the fake hand, so at ramp cycle k the motor leads the link by the
  // law's K⁻¹(g − Jᵀ f·k/1000) = a + b·k: linear in k once the motor has caught up with a.
  const auto deflection = [&](int j) { return rig.command(j) - rig.fake_hand.sample.joint_position[static_cast<std::size_t>(j)]; };
  rig.cycles(400);
  const double d400 = deflection(5);
  rig.cycles(200);
  const double d600 = deflection(5);
  rig.cycles(600);  // past the ramp: full
  const double d_full = deflection(5);
  REQUIRE(std::abs(d_full - d400) > 1e-5);
  CHECK((d600 - d400) / (d_full - d400) == Approx(200.0 / 600.0).margin(1e-9));
  rig.cycles(10);
  CHECK(deflection(5) == Approx(d_full).margin(1e-12));
  // A new setpoint while forces are applied is not ramped again: twice the force, b·1000 more.
  set.generation = 2;
  set.force.fill({0.0, 0.0, 0.1});
  rig.forces.writeFromNonRt(set);
  rig.cycles(20);
  CHECK(deflection(5) - d_full == Approx((d_full - d400) / 0.6).epsilon(1e-9));
}

TEST_CASE("Every command is held to the motor speed, the joint limits and the torque window", "[control]") {
  LoopRig rig;
  rig.cycle();
  rig.send(HandMode::MoveTo, 3.0, 100.0, 3.0);  // far and fast: the loop's 1 rad/s cap applies
  rig.cycle();
  CHECK(rig.command(1) == Approx(kFlexion + 1e-3).margin(1e-12));
  rig.cycles(2000);
  // Torque window: |K(θ − q)| ≤ 0.9 τ_max → θ ≤ q + 0.9·1.0/2.0 for the first flexion, and the
  // joint's upper limit 85° is further than that.
  CHECK(rig.command(1) == Approx(kFlexion + 0.45).margin(1e-9));
  CHECK(rig.command(2) == Approx(kFlexion + 0.9 * 0.5 / 1.5).margin(1e-9));
  // Abduction: its upper limit (15°) comes before its torque window (0.1 + 0.45 rad).
  CHECK(rig.command(0) == Approx(15.0 * M_PI / 180.0).margin(1e-9));
  CHECK(rig.fake_hand.last_command[1] == rig.command(1));
}

TEST_CASE("Holding, the loop commands θ = q + K⁻¹(g(q) + Jᵀf), checked by finite differences", "[control]") {
  LoopRig rig;
  rig.fake_arm.sample.pose.orientation = {0.9238795325112867, 0.3826834323650898, 0.0, 0.0};  // 45° about x
  rig.cycle();
  graspd::control::ForceSetpoint set;
  set.generation = 1;
  set.task_id = 1;
  set.finger_count = 5;
  for (int f = 0; f < 5; ++f) set.force[static_cast<std::size_t>(f)] = {0.3 * f - 0.6, 0.5, -0.4};
  set.contact_time_ns = rig.now - 3'000'000;  // solved for a snapshot 3 ms before the loop takes it
  rig.solvedHere(set);
  rig.forces.writeFromNonRt(set);
  auto c = rig.send(HandMode::Force);
  c.min_force_task = 1;
  rig.send(c);
  rig.cycles(1500);  // past the rate limit
  const Eigen::Vector3d gravity = graspd::online::gravityInHand(Eigen::Quaterniond(0.9238795325112867, 0.3826834323650898, 0, 0));
  for (int f = 0; f < 5; ++f) {
    graspd::online::FingerKinematics chain(rig.hand.model.fingers[static_cast<std::size_t>(f)]);
    const int off = rig.hand.model.jointOffset(f);
    std::vector<double> q{kAbduction, kFlexion, kFlexion};
    (void)chain.update(q);
    const Eigen::Vector3d force(set.force[f][0], set.force[f][1], set.force[f][2]);
    for (int k = 0; k < 3; ++k) {
      // Central differences: J column k from the tip position, g_k from the potential energy.
      const double h = 1e-6;
      std::vector<double> qp = q, qm = q;
      qp[k] += h;
      qm[k] -= h;
      (void)chain.update(qp);
      const Eigen::Vector3d tp = chain.tipPosition();
      const double vp = chain.potentialEnergy(gravity);
      (void)chain.update(qm);
      const Eigen::Vector3d tm = chain.tipPosition();
      const double vm = chain.potentialEnergy(gravity);
      const double torque = (vp - vm) / (2 * h) + ((tp - tm) / (2 * h)).dot(force);
      const double expected = q[static_cast<std::size_t>(k)] + torque / rig.stiffness[static_cast<std::size_t>(off + k)];
      CAPTURE(f, k);
      CHECK(rig.command(off + k) == Approx(expected).margin(1e-6));
    }
  }
  CHECK(rig.snap().force_generation == 1);
  CHECK(rig.snap().contact_to_force_ns == 3'000'000);
  // The law is evaluated at the posture the forces were solved for (seed §7.3.3: "for a given q
  // after contact detection"), not the newest measured one: the links pushed 0.01 rad further
  // leave θ where it is, so each spring gives K·0.01 less — a joint stiffness about that posture.
  std::vector<double> before(15);
  for (int j = 0; j < 15; ++j) before[static_cast<std::size_t>(j)] = rig.command(j);
  for (double& q : rig.fake_hand.sample.joint_position) q += 0.01;
  rig.cycles(5);
  for (int j = 0; j < 15; ++j) CHECK(rig.command(j) == Approx(before[static_cast<std::size_t>(j)]).margin(1e-12));
}

TEST_CASE("Forces solved for an earlier grasp are never applied", "[control]") {
  LoopRig rig;
  rig.cycle();
  graspd::control::ForceSetpoint old;
  old.generation = 7;
  old.task_id = 3;
  old.finger_count = 5;
  old.force.fill({0.0, 0.0, 2.0});
  rig.forces.writeFromNonRt(old);
  auto c = rig.send(HandMode::Force);
  c.min_force_task = 4;
  rig.send(c);
  rig.cycles(50);
  for (int j = 0; j < rig.joints; ++j) CHECK(rig.command(j) == (j % 3 == 0 ? kAbduction : kFlexion));  // held
  CHECK(rig.snap().force_generation == 0);
}

TEST_CASE("Each fault the loop detects latches its cause and holds the commands", "[control]") {
  LoopRig rig;
  rig.cycle();
  rig.send(HandMode::Close, 0.9, 0.4);
  rig.cycles(10);
  SECTION("hand stale") {
    rig.fake_hand.status = graspd::drivers::CycleStatus::Stale;
    rig.cycle();
    CHECK(rig.snap().fault == LoopFault::HandLink);
  }
  SECTION("tactile stale while closing") {
    rig.fake_tactile.status = graspd::drivers::CycleStatus::Stale;
    rig.cycle();
    CHECK(rig.snap().fault == LoopFault::TactileLink);
  }
  SECTION("arm fault") {
    rig.fake_arm.status = graspd::drivers::CycleStatus::Fault;
    rig.cycle();
    CHECK(rig.snap().fault == LoopFault::ArmLink);
  }
  SECTION("sustained overruns, not a single stall") {
    rig.cycle(60);  // a 60 ms stall of the machine: absorbed
    rig.cycles(100);
    CHECK(rig.snap().fault == LoopFault::None);
    // Bucket after the stall and 101 cycles: 60 − 101·0.02 = 57.98; each cycle missing one
    // deadline adds 0.98: past 100 after 43 such cycles.
    for (int i = 0; i < 42; ++i) rig.cycle(1);
    CHECK(rig.snap().fault == LoopFault::None);
    rig.cycle(1);
    CHECK(rig.snap().fault == LoopFault::Overrun);
  }
  const double held = rig.command(4);
  rig.cycles(100);
  CHECK(rig.command(4) == held);
  // In a fault a new Close is ignored, a MoveTo (the safe state's slow opening) runs.
  rig.fake_hand.status = rig.fake_tactile.status = rig.fake_arm.status = graspd::drivers::CycleStatus::Ok;
  rig.send(HandMode::Close, 0.9, 0.4);
  rig.cycles(20);
  CHECK(rig.command(4) == held);
  rig.send(HandMode::MoveTo, 0.3, 0.2);
  rig.cycles(20);
  CHECK(rig.command(4) == Approx(held - 0.004).margin(1e-9));  // 20 ms at 0.2 rad/s
  auto clear = rig.send(HandMode::Hold);
  clear.clear_fault = true;
  rig.send(clear);
  rig.cycle();
  CHECK(rig.snap().fault == LoopFault::None);
}

TEST_CASE("Holding, torque beyond its limit, a lost contact and a slipping contact are faults", "[control]") {
  graspd::control::ControlLoopSettings settings = LoopRig::defaults();
  settings.slip_distance = 0.004;
  LoopRig rig(settings);
  auto set = rig.touchAllWithSetpoint(0.5);
  auto c = rig.send(HandMode::Force);
  c.min_force_task = 1;
  c.watch_contacts = true;
  SECTION("torque") {
    set.force.fill({0.0, 0.0, 500.0});
    rig.forces.writeFromNonRt(set);
    rig.send(c);
    rig.cycles(19);
    CHECK(rig.snap().fault == LoopFault::None);
    rig.cycle();
    CHECK(rig.snap().fault == LoopFault::TorqueLimit);
  }
  SECTION("contact lost: no tactile load and no spring torque for lost_cycles") {
    rig.forces.writeFromNonRt(set);
    rig.send(c);
    rig.cycles(200);
    REQUIRE(rig.snap().fault == LoopFault::None);
    rig.fake_tactile.press(2, 0);
    rig.cycles(52);  // 3 frames to release, then 50 cycles
    CHECK(rig.snap().fault == LoopFault::ContactLost);
    CHECK(rig.snap().fault_finger == 2);
  }
  SECTION("contact lost: the finger closed onto its command, its spring slack") {
    // The torque the forces ask is K(θ − q_ref), at the posture they were solved for: a finger
    // whose object is gone closes until its link meets θ, and its measured torque falls to 0.
    rig.forces.writeFromNonRt(set);
    rig.send(c);
    rig.cycles(200);
    REQUIRE(rig.snap().fault == LoopFault::None);
    rig.fake_tactile.press(2, 0);
    for (int j = 6; j < 9; ++j) {
      rig.fake_hand.sample.joint_position[static_cast<std::size_t>(j)] = rig.command(j);
      rig.fake_hand.sample.joint_torque[static_cast<std::size_t>(j)] = 0.0;
    }
    rig.cycles(52);
    CHECK(rig.snap().fault == LoopFault::ContactLost);
    CHECK(rig.snap().fault_finger == 2);
  }
  SECTION("slip: the centre of force moves across the fingertip") {
    rig.forces.writeFromNonRt(set);
    rig.send(c);
    rig.cycles(10);
    REQUIRE(rig.snap().fault == LoopFault::None);
    // From the whole pad to its corner sensel: the centroid moves 1.5 pitches along each axis
    // (8 mm on the array), beyond the 4 mm slip distance of this rig.
    auto& pad = rig.fake_tactile.sample.fingertips[3];
    pad.fill(0);
    pad[15] = 255;
    rig.cycles(3);
    CHECK(rig.snap().fault == LoopFault::Slip);
    CHECK(rig.snap().fault_finger == 3);
  }
}

TEST_CASE("A holding cycle allocates nothing", "[control][allocation]") {
  LoopRig rig;
  rig.cycle();
  for (int f = 0; f < 5; ++f) rig.fake_tactile.press(f, 60);
  graspd::control::ForceSetpoint set;
  set.generation = 1;
  set.task_id = 1;
  set.finger_count = 5;
  set.force.fill({0.0, 0.2, 0.5});
  rig.solvedHere(set);
  rig.forces.writeFromNonRt(set);
  auto c = rig.send(HandMode::Force);
  c.min_force_task = 1;
  c.watch_contacts = true;
  rig.send(c);
  rig.cycles(10);
  graspd::testing::AllocationGuard guard;
  rig.cycles(1000);
  CHECK(guard.allocations() == 0);
  CHECK(rig.snap().force_generation == 1);
  CHECK(rig.snap().fault == LoopFault::None);
}

TEST_CASE("The flight recorder keeps the newest cycles in order", "[control][recorder]") {
  LoopRig rig;
  rig.cycles(300);  // the rig's ring holds 256
  const auto records = rig.recorder.copyFromNonRt();
  REQUIRE(records.size() == 256);
  CHECK(records.front().cycle == 300 - 255);
  CHECK(records.back().cycle == 300);
  for (std::size_t i = 1; i < records.size(); ++i) CHECK(records[i].cycle == records[i - 1].cycle + 1);
  CHECK(records.back().joint_count == 15);
  CHECK(records.back().joint_position[1] == Approx(static_cast<float>(kFlexion)));
}
