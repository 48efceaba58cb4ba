// graspd's control loop holding a grasp, on a real-time thread at 1 kHz, and the worker's
// contact-to-forces latency. The held grasp is the seed's cylinder task as the planner plans it:
// fake drivers (mocks/fakes) report the planned joint angles, the wrist pose and a tactile press
// centred on every pad, so the loop runs the flexible-joint law on the worker's robust forces
// with every check of HOLDING on. Nothing else shares the loop's thread; the machine does.
//
//   BM_HoldAt1kHz          a hold of GRASPD_BENCH_HOLD_S seconds (60 by default): wake-up latency
//                          p50/p99/p99.9/max, execution p50/max, overruns and missed deadlines
//   BM_ContactToForces     a contact moved by 2 mm on the fingertip: the time from the loop's
//                          snapshot of it to the loop applying the worker's new forces
//   BM_LoopAgainstCyclictest  cyclictest (rt-tests) with the loop's priority and period, then
//                          the loop holding, GRASPD_BENCH_FLOOR_S seconds each (30 by default):
//                          both wake-up latency distributions and the ratio of their p99
//   BM_ApproachForPlan     the approach and pre-shape search (planApproach) for the planned
//                          grasp, as the supervisor runs it when a plan arrives
// Run: build-bench/bench/bench_graspd --benchmark_repetitions=1 (docs/benchmarks.md).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <memory>
#include <string>
#include <thread>

#include "config/daemon_config.hpp"
#include "config/plan_request.hpp"
#include "config/planned_grasp.hpp"
#include "control/control_loop.hpp"
#include "mocks/fake_drivers.hpp"
#include "rt/periodic_loop.hpp"
#include "rt/thread_setup.hpp"
#include "sequencer/approach_planner.hpp"
#include "sequencer/grasp_motion.hpp"
#include "worker/grasp_worker.hpp"
#include "cyclictest_floor.hpp"

namespace {

using namespace graspd;

struct HeldGrasp {
  config::PlanRequest request = config::readPlanRequest(std::string(GRASPD_SOURCE_DIR) + "/config/scenarios/seed_cylinder_task.yaml");
  config::PlannedGrasp plan = config::planRequest(request);
};

const HeldGrasp& heldGrasp() {
  static const HeldGrasp grasp;
  return grasp;
}

// The loop, its fakes, its buffers and the worker, holding the planned grasp.
struct HoldRig {
  const HeldGrasp& grasp = heldGrasp();
  const config::HandConfig& hand = grasp.request.hand;
  int joints = hand.model.jointCount();
  mocks::FakeHand fake_hand{joints};
  mocks::FakeTactile fake_tactile{hand.model.fingerCount()};
  mocks::FakeArm fake_arm;
  rt::ToRtBuffer<control::LoopCommand> commands;
  rt::ToRtBuffer<control::ForceSetpoint> forces;
  rt::FromRtBuffer<control::LoopSnapshot> to_supervisor, to_worker;
  control::FlightRecorder recorder{4000};
  std::vector<double> stiffness, torque_limits;
  std::unique_ptr<control::ControlLoop> loop;
  std::unique_ptr<worker::GraspWorker> worker;
  std::shared_ptr<worker::ForceTask> task = std::make_shared<worker::ForceTask>();

  HoldRig() {
    for (int f = 0; f < hand.model.fingerCount(); ++f)
      for (const auto& j : hand.joints) {
        stiffness.push_back(j.stiffness);
        torque_limits.push_back(j.torque_limit);
      }
    const Eigen::VectorXd& q = grasp.plan.result.final().posture;
    for (int j = 0; j < joints; ++j) fake_hand.sample.joint_position[j] = fake_hand.sample.motor_position[j] = q[j];
    for (int f = 0; f < hand.model.fingerCount(); ++f) fake_tactile.press(f, 80);
    fake_arm.sample.pose = sequencer::toWristPose(grasp.plan.wrist_in_world);
    control::ControlLoopSettings settings;
    settings.limits.torque_margin = 0.9;
    // The benchmark measures timing: a stall of the machine must not end the hold early (the
    // missed deadlines are counted and reported instead).
    settings.overrun_budget = 1e12;
    loop = std::make_unique<control::ControlLoop>(hand.model, stiffness, torque_limits, *hand.fingertip_cloud, settings,
                                                  control::LoopDrivers{&fake_hand, &fake_tactile, &fake_arm},
                                                  control::LoopChannels{&commands, &forces, &to_supervisor, &to_worker, nullptr, &recorder, nullptr});
    worker = std::make_unique<worker::GraspWorker>(hand.model, torque_limits, worker::WorkerSettings{}, forces, to_worker);
    task->id = 1;
    task->shape = grasp.request.object.model;
    task->object_in_hand = grasp.plan.wrist_in_world.inverse() * grasp.request.object.pose;
    task->contact_uncertainty = 0.002;
    task->center_of_mass_uncertainty = 0.01;
  }
  void hold() {
    control::LoopCommand c;
    c.generation = 1;
    c.mode = control::HandMode::Force;
    c.watch_contacts = true;
    c.min_force_task = 1;
    commands.writeFromNonRt(c);
    worker->start();
    (void)worker->setForceTask(task);
  }
};

double envSeconds(const char* name, double fallback) {
  const char* v = std::getenv(name);
  return v != nullptr ? std::atof(v) : fallback;
}

// What a hold at 1 kHz measured.
struct HoldTiming {
  rt::TimingStats wake, exec;
  std::uint64_t cycles = 0, overruns = 0, missed = 0;
  std::string realtime;  // what the thread's set-up was granted
};

// The loop holds the rig's grasp on a real-time thread set up as graspd sets up its own.
HoldTiming holdFor(HoldRig& rig, double seconds) {
  rt::PeriodicLoop clock(1'000'000);
  std::atomic<bool> running{true};
  rt::RealtimeReport report;
  std::thread loop_thread([&] {
    rt::RealtimeSettings s;
    s.thread_name = "bench_loop";
    report = rt::setUpRealtimeThread(s);
    clock.run(running, [&](const rt::CycleTiming& t) { rig.loop->cycle(t.wake_ns, t.missed_before, t.wake_ns - t.deadline_ns); });
  });
  std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
  running.store(false);
  loop_thread.join();
  return {clock.wakeLatency().stats(), clock.execution().stats(), clock.cycles(), clock.overruns(), clock.missedDeadlines(), report.summary()};
}

void BM_HoldAt1kHz(benchmark::State& state) {
  HoldRig rig;
  rig.hold();
  const double seconds = envSeconds("GRASPD_BENCH_HOLD_S", 60.0);
  for (auto _ : state) {
    const HoldTiming t = holdFor(rig, seconds);
    state.counters["cycles"] = static_cast<double>(t.cycles);
    state.counters["wake_p50_us"] = static_cast<double>(t.wake.p50_ns) * 1e-3;
    state.counters["wake_p99_us"] = static_cast<double>(t.wake.p99_ns) * 1e-3;
    state.counters["wake_p999_us"] = static_cast<double>(t.wake.p999_ns) * 1e-3;
    state.counters["wake_max_us"] = static_cast<double>(t.wake.max_ns) * 1e-3;
    state.counters["exec_p50_us"] = static_cast<double>(t.exec.p50_ns) * 1e-3;
    state.counters["exec_max_us"] = static_cast<double>(t.exec.max_ns) * 1e-3;
    state.counters["overruns"] = static_cast<double>(t.overruns);
    state.counters["missed"] = static_cast<double>(t.missed);
    state.counters["holding"] = rig.loop->snapshot().force_generation > 0 && rig.loop->snapshot().fault == control::LoopFault::None;
    state.counters["fault"] = static_cast<double>(rig.loop->snapshot().fault);
    state.counters["force_solves"] = static_cast<double>(rig.loop->snapshot().force_generation);
    state.SetLabel(t.realtime);
  }
  rig.worker->stop();
}
BENCHMARK(BM_HoldAt1kHz)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

void BM_ContactToForces(benchmark::State& state) {
  HoldRig rig;
  rig.hold();
  rt::PeriodicLoop clock(1'000'000);
  std::atomic<bool> running{true};
  std::thread loop_thread([&] {
    rt::RealtimeSettings s;
    s.thread_name = "bench_loop";
    (void)rt::setUpRealtimeThread(s);
    clock.run(running, [&](const rt::CycleTiming& t) { rig.loop->cycle(t.wake_ns, t.missed_before, t.wake_ns - t.deadline_ns); });
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // the first solve is in
  std::vector<double> latencies;
  int moved = 0;
  for (auto _ : state) {
    // Move the index's contact 2 mm across its pad (the row pressed harder on one side), wait
    // for the loop to apply forces solved for it.
    auto& pad = rig.fake_tactile.sample.fingertips[1];
    for (int i = 0; i < 16; ++i) pad[static_cast<std::size_t>(i)] = static_cast<std::uint8_t>((moved % 2 == 0) == (i % 4 < 2) ? 120 : 40);
    ++moved;
    const std::uint64_t before = rig.loop->snapshot().force_generation;
    while (rig.loop->snapshot().force_generation == before) std::this_thread::sleep_for(std::chrono::microseconds(50));
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
    latencies.push_back(static_cast<double>(rig.loop->snapshot().contact_to_force_ns) * 1e-6);
    state.SetIterationTime(latencies.back() * 1e-3);
  }
  running.store(false);
  loop_thread.join();
  rig.worker->stop();
  std::sort(latencies.begin(), latencies.end());
  state.counters["median_ms"] = latencies[latencies.size() / 2];
  state.counters["max_ms"] = latencies.back();
}
BENCHMARK(BM_ContactToForces)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(50);

// The machine's floor first: cyclictest at the loop's priority and period, one thread, memory
// locked; then graspd's loop holding the grasp, as long. p99_ratio is the loop's wake-up p99 over
// cyclictest's (target ≤ 1.5): what the loop's own thread, work and memory add to the wake-up.
void BM_LoopAgainstCyclictest(benchmark::State& state) {
  const double seconds = envSeconds("GRASPD_BENCH_FLOOR_S", 30.0);
  HoldRig rig;
  for (auto _ : state) {
    bench::CyclictestSettings settings;
    settings.seconds = seconds;
    settings.priority = rt::RealtimeSettings{}.priority;
    const bench::CyclictestFloor floor = bench::runCyclictest(settings);
    if (!floor.error.empty()) {
      state.SkipWithError(floor.error.c_str());
      break;
    }
    rig.hold();
    const HoldTiming loop = holdFor(rig, seconds);
    const auto us = [](std::int64_t ns) { return static_cast<double>(ns) * 1e-3; };
    state.counters["floor_n"] = static_cast<double>(floor.count);
    state.counters["floor_p50_us"] = us(floor.p50_ns);
    state.counters["floor_p99_us"] = us(floor.p99_ns);
    state.counters["floor_p999_us"] = us(floor.p999_ns);
    state.counters["floor_max_us"] = us(floor.max_ns);
    state.counters["loop_n"] = static_cast<double>(loop.wake.count);
    state.counters["loop_p50_us"] = us(loop.wake.p50_ns);
    state.counters["loop_p99_us"] = us(loop.wake.p99_ns);
    state.counters["loop_p999_us"] = us(loop.wake.p999_ns);
    state.counters["loop_max_us"] = us(loop.wake.max_ns);
    state.counters["p99_ratio"] = us(loop.wake.p99_ns) / std::max(us(floor.p99_ns), 1.0);
    state.SetLabel("loop: " + loop.realtime);
  }
  rig.worker->stop();
}
BENCHMARK(BM_LoopAgainstCyclictest)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

// The seed task's plan with config/graspd.yaml's sequence settings, as the sequencer's startPlan
// passes them.
void BM_ApproachForPlan(benchmark::State& state) {
  const HeldGrasp& g = heldGrasp();
  const config::DaemonConfig daemon = config::loadDaemonConfig(std::string(GRASPD_SOURCE_DIR) + "/config/graspd.yaml");
  const config::SequenceConfig& seq = daemon.sequence;
  sequencer::ApproachSettings settings;
  settings.distance = seq.approach_distance;
  settings.preshape.opening = seq.preshape_opening;
  settings.preshape.standoff = seq.preshape_standoff;
  settings.preshape.overshoot = seq.overshoot;
  settings.clearance = seq.approach_clearance;
  const online::HandModel& hand = g.request.hand.model;
  const Eigen::VectorXd planned = g.plan.result.final().posture.head(hand.jointCount());
  sequencer::Approach a;
  for (auto _ : state) {
    a = sequencer::planApproach(hand, *g.request.object.model, g.request.object.pose, g.plan.wrist_in_world, planned,
                                seq.open_posture, settings);
    benchmark::DoNotOptimize(a.found);
  }
  state.counters["found"] = a.found;
  state.SetLabel(a.description);
}
BENCHMARK(BM_ApproachForPlan)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
