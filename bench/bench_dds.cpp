// graspd's DDS interface on loopback (shared memory and UDP, as graspd runs by default).
//
//   BM_StatusDelivery/100, /1000   a GraspStatus of the seed's hand (5 fingers, 15 joints) written
//                                  at 100 Hz and 1 kHz for GRASPD_BENCH_STATUS_S seconds (5) with
//                                  the status QoS (best-effort, keep-last 1) to a reader polling
//                                  as graspctl does: received / sent (target ≥ 99.5 %) and the
//                                  one-way latency p50 / p99
//   BM_GoalToPlan                  graspd in-process (GraspService + DdsAdapter against an
//                                  in-process MockWorld): a goal written on graspd/goal until its
//                                  GraspPlan is read, beside the planner's own time for it
//                                  (stage times in the plan): the difference is what graspd and
//                                  DDS add. Of that, the same goal parsed by graspd's intake and
//                                  planned in this thread gives the intake's time and the
//                                  planner's time outside its stages
//   BM_ContactToForcesOverDds      the same graspd holding the seed's cylinder: each GraspForces
//                                  read, from the loop's snapshot of the contacts it was solved
//                                  for (contact_stamp_ns) to its arrival, beside the solve itself
// Each with DDS Security off (/0) and on (/1), side by side in the same run: on, every
// participant has an identity of a throw-away PKI made by scripts/make_dds_pki.sh (status from
// graspd's to an observer's; goals from an operator's), under config/dds_security's governance
// (discovery, liveliness, submessages and data of graspd/* encrypted).
// Run: build-bench/bench/bench_dds (docs/benchmarks.md).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <thread>
#include <vector>

#include <fastdds/dds/publisher/DataWriter.hpp>
#include <spdlog/sinks/null_sink.h>
#include <spdlog/spdlog.h>

#include "config/daemon_config.hpp"
#include "config/document_file.hpp"
#include "config/planned_grasp.hpp"
#include "daemon/graspd_rig.hpp"
#include "daemon_client.hpp"
#include "dds/dds_adapter.hpp"
#include "dds/goal_message.hpp"
#include "mocks/mock_world.hpp"
#include "mocks/world_config.hpp"
#include "rt/monotonic_clock.hpp"
#include "service/goal_intake.hpp"

namespace {

using namespace graspd;

// The PKI of this run, made once (its folders graspd/, operator/, observer/).
const std::string& benchPki() {
  static const std::string dir = [] {
    char name[] = "/tmp/graspd-bench-pki-XXXXXX";
    if (mkdtemp(name) == nullptr) std::abort();
    const std::string out = std::string(name) + "/pki";
    const std::string make = "bash " GRASPD_SOURCE_DIR "/scripts/make_dds_pki.sh " + out + " > /dev/null";
    if (std::system(make.c_str()) != 0) std::abort();
    return out;
  }();
  return dir;
}

// A role's files when secured, none otherwise.
config::DdsSecurityFiles securityOf(bool secured, const char* role) {
  return secured ? config::securityFilesIn(benchPki() + "/" + role) : config::DdsSecurityFiles{};
}

double envSeconds(const char* name, double fallback) {
  const char* v = std::getenv(name);
  return v != nullptr ? std::atof(v) : fallback;
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(p * static_cast<double>(v.size() - 1))];
}

graspd::GraspStatus seedSizedStatus() {
  graspd::GraspStatus s;
  s.goal_id("seed-cylinder");
  s.state("HOLDING");
  s.outcome("none");
  for (const char* f : {"thumb", "index", "middle", "ring", "little"}) {
    graspd::FingerStatus fs;
    fs.finger(f);
    fs.contact(true);
    fs.point_valid(true);
    s.fingers().push_back(fs);
  }
  s.joint_angles(std::vector<double>(15, 0.3));
  s.motor_commands(std::vector<double>(15, 0.35));
  s.joint_torques(std::vector<double>(15, 0.05));
  return s;
}

void BM_StatusDelivery(benchmark::State& state) {
  const double rate = static_cast<double>(state.range(0));
  const bool secured = state.range(1) != 0;
  const double seconds = envSeconds("GRASPD_BENCH_STATUS_S", 5.0);
  const int domain = 230 + static_cast<int>(state.range(0) % 2);
  for (auto _ : state) {
    graspd::dds::DdsParticipant writer_side({domain, {}, securityOf(secured, "graspd")}, "bench-writer");
    graspd::dds::DdsParticipant reader_side({domain, {}, securityOf(secured, "observer")}, "bench-reader");
    auto& writer = writer_side.writer(graspd::dds::Topic::Status);
    auto& reader = reader_side.reader(graspd::dds::Topic::Status);
    while (writer_side.matchedReaders(graspd::dds::Topic::Status) == 0) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    std::this_thread::sleep_for(std::chrono::milliseconds(200));  // discovery completes both ways
    std::atomic<bool> writing{true};
    std::vector<double> latency;
    std::uint64_t received = 0;
    std::thread reading([&] {
      graspd::GraspStatus in;
      while (writing.load() || graspd::dds::waitForData(reader, 0.05)) {
        if (!graspd::dds::waitForData(reader, 0.01)) continue;
        while (graspd::dds::takeNext(reader, in)) {
          ++received;
          latency.push_back(static_cast<double>(rt::monotonicNowNs() - in.stamp_ns()) * 1e-3);
        }
      }
    });
    graspd::GraspStatus s = seedSizedStatus();
    const std::int64_t period = static_cast<std::int64_t>(1e9 / rate);
    const std::int64_t start = rt::monotonicNowNs();
    std::uint64_t sent = 0;
    for (std::int64_t next = start; next < start + static_cast<std::int64_t>(seconds * 1e9); next += period) {
      while (rt::monotonicNowNs() < next) std::this_thread::sleep_for(std::chrono::microseconds(50));
      s.stamp_ns(rt::monotonicNowNs());
      if (writer.write(&s)) ++sent;
    }
    writing.store(false);
    reading.join();
    state.counters["sent"] = static_cast<double>(sent);
    state.counters["received"] = static_cast<double>(received);
    state.counters["delivered_pct"] = 100.0 * static_cast<double>(received) / static_cast<double>(sent);
    state.counters["latency_p50_us"] = percentile(latency, 0.5);
    state.counters["latency_p99_us"] = percentile(latency, 0.99);
  }
}
BENCHMARK(BM_StatusDelivery)
    ->ArgNames({"hz", "secured"})
    ->Args({100, 0})
    ->Args({100, 1})
    ->Args({1000, 0})
    ->Args({1000, 1})
    ->Iterations(1)
    ->Unit(benchmark::kSecond);

// graspd in this process with its DDS adapter on a domain of its own, and a client (with DDS
// Security: graspd's identity and an operator's).
struct DdsGraspd {
  static constexpr int kDomain = 232;
  explicit DdsGraspd(bool with_security) : secured(with_security) {
    adapter->start();
    (void)client.waitForGraspd(graspd::dds::Topic::Goal, 30.0);
  }
  bool secured;
  config::DaemonConfig adapter_config;  // the rig's, on the benchmark's domain
  std::unique_ptr<graspd::dds::DdsAdapter> adapter;
  graspd::testing::GraspdRig rig{[this](service::GraspService& s, const config::DaemonConfig& c) {
    adapter_config = c;
    adapter_config.dds.domain = kDomain;
    adapter_config.dds.security = securityOf(secured, "graspd");
    adapter = std::make_unique<graspd::dds::DdsAdapter>(
        s, adapter_config, std::make_shared<spdlog::logger>("bench", std::make_shared<spdlog::sinks::null_sink_mt>()));
    return adapter.get();
  }};
  graspctl::DaemonClient client{clientOptions(secured), graspctl::ClientUse::Goal};

  ~DdsGraspd() {
    adapter->stop();
    rig.stop();
  }
  static graspctl::ClientOptions clientOptions(bool secured) {
    graspctl::ClientOptions o;
    o.domain = kDomain;
    if (secured) o.security = benchPki() + "/operator";
    return o;
  }
  // Statuses until pred holds (false after `seconds`).
  template <class Pred>
  bool waitFor(Pred pred, double seconds) {
    const std::int64_t until = rt::monotonicNowNs() + static_cast<std::int64_t>(seconds * 1e9);
    graspd::GraspStatus s;
    while (rt::monotonicNowNs() < until)
      if (client.nextStatus(s, 0.1) && pred(s)) return true;
    return false;
  }
};

graspd::GraspGoal seedGoal(const std::string& id) {
  graspd::GraspGoal g = graspd::dds::graspGoal(config::readDocumentFile(graspd::testing::configPath("scenarios/seed_cylinder_task.yaml")), id).goal;
  g.options().skip_task(true);
  g.uncertainty().center_of_mass_given(true);
  g.uncertainty().center_of_mass_uncertainty(0.02);
  return g;
}

// The goal as graspd's intake parses it, planned in this thread as the worker plans it: the
// wall time of config::planRequest, and how much of it lies outside the two stages' times (the
// closing posture, the search's set-up, the plan placed in {W}).
struct InProcessPlan {
  double intake = 0.0;  // s: the goal message to the plan request (dds::goalRequest, parseGoal)
  double wall = 0.0, outside_stages = 0.0;  // s
};
InProcessPlan planInProcess(const graspd::GraspGoal& goal, const config::DaemonConfig& config) {
  const std::int64_t start = rt::monotonicNowNs();
  const auto parsed = service::parseGoal(graspd::dds::goalRequest(goal, config), config);
  const std::int64_t t0 = rt::monotonicNowNs();
  const config::PlannedGrasp plan = config::planRequest(*parsed.request);
  InProcessPlan out;
  out.intake = static_cast<double>(t0 - start) * 1e-9;
  out.wall = static_cast<double>(rt::monotonicNowNs() - t0) * 1e-9;
  out.outside_stages =
      out.wall - plan.result.stage1.seconds - (plan.result.stage2 ? plan.result.stage2->seconds : 0.0);
  return out;
}

void BM_GoalToPlan(benchmark::State& state) {
  DdsGraspd graspd(state.range(0) != 0);
  std::vector<double> through_dds, planner, in_process, outside_stages, intake;
  int n = 0;
  for (auto _ : state) {
    const std::string id = "plan-" + std::to_string(++n);
    const std::int64_t sent = rt::monotonicNowNs();
    (void)graspd.client.send(seedGoal(id));
    graspd::GraspPlan plan;
    while (!(graspd.client.takePlan(plan) && plan.goal_id() == id)) std::this_thread::sleep_for(std::chrono::microseconds(200));
    through_dds.push_back(static_cast<double>(rt::monotonicNowNs() - sent) * 1e-9);
    planner.push_back(plan.stage1_time() + plan.stage2_time());
    state.PauseTiming();
    const InProcessPlan alone = planInProcess(seedGoal(id), graspd.adapter_config);
    in_process.push_back(alone.wall);
    outside_stages.push_back(alone.outside_stages);
    intake.push_back(alone.intake);
    graspd::GraspCommand abort;
    abort.kind(graspd::COMMAND_ABORT);
    (void)graspd.waitFor([](const graspd::GraspStatus& s) { return s.state() != "PLANNING"; }, 60.0);
    (void)graspd.client.send(abort);
    (void)graspd.waitFor([](const graspd::GraspStatus& s) { return s.state() == "IDLE"; }, 120.0);
    state.ResumeTiming();
  }
  state.counters["goal_to_plan_p50_s"] = percentile(through_dds, 0.5);
  state.counters["planner_p50_s"] = percentile(planner, 0.5);
  state.counters["added_p50_ms"] = 1e3 * (percentile(through_dds, 0.5) - percentile(planner, 0.5));
  state.counters["in_process_p50_s"] = percentile(in_process, 0.5);
  state.counters["in_process_outside_stages_p50_ms"] = 1e3 * percentile(outside_stages, 0.5);
  state.counters["in_process_intake_p50_ms"] = 1e3 * percentile(intake, 0.5);
}
BENCHMARK(BM_GoalToPlan)->ArgName("secured")->Arg(0)->Arg(1)->Iterations(5)->Unit(benchmark::kSecond)->UseRealTime();

void BM_ContactToForcesOverDds(benchmark::State& state) {
  DdsGraspd graspd(state.range(0) != 0);
  std::vector<double> arrival, solve;
  for (auto _ : state) {
    graspd::GraspGoal goal = seedGoal("forces");
    goal.options().hold_time(envSeconds("GRASPD_BENCH_HOLD_S", 10.0));
    (void)graspd.client.send(goal);
    // Forces are taken the moment they arrive, on a thread of their own, as a client that
    // follows them would; the status tells when the goal is over.
    std::atomic<bool> over{false};
    std::thread follower([&] {
      graspd::GraspForces f;
      while (!over.load()) {
        if (!graspd.client.nextForces(f, 0.05)) continue;
        const std::int64_t now = rt::monotonicNowNs();
        if (!f.feasible() || f.contact_stamp_ns() <= 0) continue;
        arrival.push_back(static_cast<double>(now - f.contact_stamp_ns()) * 1e-6);
        solve.push_back(f.solve_time() * 1e3);
      }
    });
    graspd::GraspStatus s;
    while (graspd.client.nextStatus(s, 1.0) && !(s.goal_id() == "forces" && (s.state() == "IDLE" || s.state() == "FAULT"))) {
    }
    over.store(true);
    follower.join();
    state.counters["outcome_succeeded"] = s.outcome() == "succeeded" ? 1.0 : 0.0;
  }
  state.counters["solutions"] = static_cast<double>(arrival.size());
  state.counters["contact_to_dds_p50_ms"] = percentile(arrival, 0.5);
  state.counters["contact_to_dds_p99_ms"] = percentile(arrival, 0.99);
  state.counters["solve_p50_ms"] = percentile(solve, 0.5);
}
BENCHMARK(BM_ContactToForcesOverDds)->ArgName("secured")->Arg(0)->Arg(1)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
