// graspd's DDS types as other programs will see them: the type names of the public interface,
// the CDR bytes on the wire (derived by hand from the CDR rules of OMG DDS-XTypes §7.4: little-
// endian encapsulation header, 4-byte-aligned lengths and enums, strings with their NUL),
// every field surviving a serialise–deserialise round trip, and broken payloads refused.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <vector>

#include <fastdds/rtps/common/SerializedPayload.h>

#include "config/daemon_config.hpp"
#include "dds/goal_message.hpp"
#include "graspdPubSubTypes.h"

namespace {

using eprosima::fastrtps::rtps::SerializedPayload_t;

template <class PubSub, class T>
SerializedPayload_t serialized(T& value) {
  PubSub type;
  SerializedPayload_t payload(type.getSerializedSizeProvider(&value)());
  REQUIRE(type.serialize(&value, &payload));
  return payload;
}

template <class PubSub, class T>
T roundTrip(T& value) {
  SerializedPayload_t payload = serialized<PubSub>(value);
  T back;
  PubSub type;
  REQUIRE(type.deserialize(&payload, &back));
  return back;
}

graspd::Vector3 vec(double x, double y, double z) {
  graspd::Vector3 v;
  v.x(x);
  v.y(y);
  v.z(z);
  return v;
}

graspd::GraspGoal seedLikeGoal() {
  graspd::GraspGoal g;
  g.goal_id("seed-1");
  g.object_spec().shape(graspd::SHAPE_CYLINDER);
  g.object_spec().dimensions({0.0225, 0.13});
  g.object_spec().pose().position(vec(0.55, 0.0, 0.25));
  g.object_spec().pose().orientation().w(0.7071067811865476);
  g.object_spec().pose().orientation().x(0.7071067811865476);
  g.object_spec().mass(0.1);
  g.friction(0.3);
  g.task().form(graspd::TASK_ROTATION);
  g.task().gravity(vec(0.0, -9.81, 0.0));
  g.task().rotation_axis(vec(0.0, 0.0, 1.0));
  g.task().rotation_angles({0.0, 0.5235987755982988, 1.0471975511965976, 1.5707963267948966});
  g.task().grasp_force(20.0);
  g.uncertainty().joint_error(0.02617993877991494);
  g.uncertainty().contact_deviation_given(true);
  g.uncertainty().contact_deviation(0.004);
  g.uncertainty().center_of_mass_given(true);
  g.uncertainty().center_of_mass_uncertainty(0.02);
  g.options().skip_task(false);
  g.options().hold_time(0.5);
  return g;
}

}  // namespace

TEST_CASE("The topic types carry the names of graspd's public interface", "[dds]") {
  CHECK(graspd::GraspGoalPubSubType().getName() == std::string("graspd::GraspGoal"));
  CHECK(graspd::GraspCommandPubSubType().getName() == std::string("graspd::GraspCommand"));
  CHECK(graspd::GraspStatusPubSubType().getName() == std::string("graspd::GraspStatus"));
  CHECK(graspd::GraspPlanPubSubType().getName() == std::string("graspd::GraspPlan"));
  CHECK(graspd::GraspForcesPubSubType().getName() == std::string("graspd::GraspForces"));
}

TEST_CASE("A GraspCommand is the CDR bytes the standard gives", "[dds]") {
  graspd::GraspCommand command;
  command.goal_id("g1");
  command.kind(graspd::COMMAND_RESET);
  const SerializedPayload_t payload = serialized<graspd::GraspCommandPubSubType>(command);
  // Encapsulation CDR_LE (0x0001, options 0); the string: length 3 with its NUL, "g1\0", one
  // byte of padding to the enum's 4-byte alignment; the enum: COMMAND_RESET = 2.
  const std::vector<unsigned char> expected{0x00, 0x01, 0x00, 0x00, 0x03, 0x00, 0x00, 0x00,
                                            'g',  '1',  0x00, 0x00, 0x02, 0x00, 0x00, 0x00};
  REQUIRE(payload.length == expected.size());
  CHECK(std::memcmp(payload.data, expected.data(), expected.size()) == 0);
}

TEST_CASE("A Vector3 is three little-endian doubles after the encapsulation", "[dds]") {
  graspd::Vector3 v = vec(1.0, -2.0, 0.5);
  const SerializedPayload_t payload = serialized<graspd::Vector3PubSubType>(v);
  REQUIRE(payload.length == 4 + 3 * 8);
  double read[3];
  std::memcpy(read, payload.data + 4, sizeof read);
  CHECK(read[0] == 1.0);
  CHECK(read[1] == -2.0);
  CHECK(read[2] == 0.5);
}

TEST_CASE("Every field of a goal, a status, a plan and forces survives the wire", "[dds]") {
  graspd::GraspGoal goal = seedLikeGoal();
  goal.options().use_plan(true);
  goal.options().plan().feasible(true);
  goal.options().plan().joint_angles({0.1, 0.2, 0.3});
  const graspd::GraspGoal goal_back = roundTrip<graspd::GraspGoalPubSubType>(goal);
  CHECK(goal_back == goal);
  CHECK(goal_back.task().rotation_angles().size() == 4);
  CHECK(goal_back.object_spec().dimensions()[1] == 0.13);

  graspd::GraspStatus status;
  status.goal_id("seed-1");
  status.state("HOLDING");
  status.outcome("none");
  status.task_state(2);
  graspd::FingerStatus finger;
  finger.finger("thumb");
  finger.contact(true);
  finger.point_valid(true);
  finger.contact_point(vec(0.5, 0.01, 0.26));
  finger.normal_force(1.25);
  status.fingers(std::vector<graspd::FingerStatus>(5, finger));
  status.joint_angles(std::vector<double>(15, 0.25));
  status.motor_commands(std::vector<double>(15, 0.3));
  status.joint_torques(std::vector<double>(15, -0.05));
  status.loop().overruns(3);
  status.loop().cycles(123456789012ULL);
  status.loop().wake_latency_p99(74e-6);
  status.stamp_ns(1'700'000'000'123'456'789LL);
  status.object_poses(312);
  status.object_poses_refused(2);
  status.object_pose_source("camera-1");
  status.object_pose_age(0.035);
  const graspd::GraspStatus status_back = roundTrip<graspd::GraspStatusPubSubType>(status);
  CHECK(status_back == status);
  CHECK(status_back.stamp_ns() == 1'700'000'000'123'456'789LL);
  CHECK(status_back.object_pose_source() == "camera-1");  // the appended fields, after the old ones

  graspd::GraspPlan plan;
  plan.goal_id("seed-1");
  plan.feasible(false);
  plan.failure("rhc: fingertip 3 off the surface by 2 mm");
  graspd::PlannedContact contact;
  contact.finger("index");
  contact.position(vec(0.54, 0.02, 0.27));
  contact.normal(vec(0.0, -1.0, 0.0));
  contact.deviated({vec(0.541, 0.02, 0.27), vec(0.539, 0.02, 0.27)});
  plan.contacts({contact, contact});
  plan.q_distance(-0.12);
  CHECK(roundTrip<graspd::GraspPlanPubSubType>(plan) == plan);

  graspd::GraspForces forces;
  forces.goal_id("seed-1");
  forces.task_state(3);
  forces.feasible(true);
  graspd::ContactForce f;
  f.finger("ring");
  f.force(vec(0.1, 0.2, 2.0));
  f.margin(0.4);
  forces.contacts({f});
  forces.joint_torques(std::vector<double>(15, 0.1));
  forces.reduced_friction(0.27);
  CHECK(roundTrip<graspd::GraspForcesPubSubType>(forces) == forces);
}

TEST_CASE("Broken payloads are refused, not read past their end", "[dds]") {
  graspd::GraspGoal goal = seedLikeGoal();
  SerializedPayload_t payload = serialized<graspd::GraspGoalPubSubType>(goal);
  graspd::GraspGoalPubSubType type;
  graspd::GraspGoal back;
  SECTION("truncated in the middle of the task") {
    payload.length /= 2;
    CHECK_FALSE(type.deserialize(&payload, &back));
  }
  SECTION("a string whose length runs past the payload") {
    // The goal id's length, right after the encapsulation, claims a megabyte.
    const std::uint32_t huge = 1u << 20;
    std::memcpy(payload.data + 4, &huge, sizeof huge);
    CHECK_FALSE(type.deserialize(&payload, &back));
  }
}

TEST_CASE("What the generated code lets through (a sequence past its bound, an enum out of range), graspd refuses by IDL field", "[dds]") {
  // fastddsgen 2.3 writes and reads a bounded sequence past its bound and casts any enum value:
  // such a goal arrives as a faulty writer sent it. graspd's goal intake must refuse it, naming
  // the field of graspd.idl.
  const auto config = graspd::config::loadDaemonConfig(std::string(GRASPD_SOURCE_DIR) + "/config/sim/graspd.yaml");
  graspd::GraspGoal goal = seedLikeGoal();
  CHECK_NOTHROW(graspd::dds::goalRequest(goal, config));  // the goal as it should be is taken
  SECTION("four dimensions in a sequence<double, 3>") {
    goal.object_spec().dimensions({0.1, 0.2, 0.3, 0.4});
    const graspd::GraspGoal back = roundTrip<graspd::GraspGoalPubSubType>(goal);
    REQUIRE(back.object_spec().dimensions().size() == 4);  // it did cross the wire
    CHECK_THROWS_WITH(graspd::dds::goalRequest(back, config), Catch::StartsWith("object_spec.dimensions"));
  }
  SECTION("ObjectShape 7, of four") {
    goal.object_spec().shape(static_cast<graspd::ObjectShape>(7));
    const graspd::GraspGoal back = roundTrip<graspd::GraspGoalPubSubType>(goal);
    REQUIRE(static_cast<int>(back.object_spec().shape()) == 7);
    CHECK_THROWS_WITH(graspd::dds::goalRequest(back, config), Catch::StartsWith("object_spec.shape"));
  }
  SECTION("ObjectPoseSource 3, of three") {
    goal.options().pose_source(static_cast<graspd::ObjectPoseSource>(3));
    const graspd::GraspGoal back = roundTrip<graspd::GraspGoalPubSubType>(goal);
    REQUIRE(static_cast<int>(back.options().pose_source()) == 3);
    CHECK_THROWS_WITH(graspd::dds::goalRequest(back, config),
                      Catch::StartsWith("options.pose_source") && Catch::Contains("POSE_FROM_TOPIC"));
  }
}

TEST_CASE("A goal's pose source reaches graspd's intake as sent, and a client that leaves it means the goal's pose", "[dds]") {
  const auto config = graspd::config::loadDaemonConfig(std::string(GRASPD_SOURCE_DIR) + "/config/sim/graspd.yaml");
  graspd::GraspGoal goal = seedLikeGoal();
  CHECK(graspd::dds::goalRequest(goal, config).pose_source == graspd::sequencer::ObjectPoseSource::Goal);
  goal.options().pose_source(graspd::POSE_FROM_LAST_PUT_DOWN);
  const graspd::GraspGoal back = roundTrip<graspd::GraspGoalPubSubType>(goal);
  CHECK(graspd::dds::goalRequest(back, config).pose_source == graspd::sequencer::ObjectPoseSource::LastPutDown);
  goal.options().pose_source(graspd::POSE_FROM_TOPIC);
  const graspd::GraspGoal topic = roundTrip<graspd::GraspGoalPubSubType>(goal);
  const graspd::service::GoalRequest request = graspd::dds::goalRequest(topic, config);
  CHECK(request.pose_source == graspd::sequencer::ObjectPoseSource::Topic);
  CHECK_FALSE(request.observed.has_value());  // the adapter adds the sample, not the conversion
}

TEST_CASE("An ObjectPoseSample crosses the wire whole: CDR keeps the source, shape, dimensions, pose and latency", "[dds]") {
  graspd::ObjectPoseSample s;
  s.source("camera-1");
  s.shape(graspd::SHAPE_BOX);
  s.dimensions({0.04, 0.05, 0.06});
  s.pose().position().x(0.61);
  s.pose().position().z(0.042);
  s.pose().orientation().w(std::sqrt(0.5));
  s.pose().orientation().z(std::sqrt(0.5));
  s.latency(0.035);
  const graspd::ObjectPoseSample back = roundTrip<graspd::ObjectPoseSamplePubSubType>(s);
  CHECK(back.source() == "camera-1");
  CHECK(back.shape() == graspd::SHAPE_BOX);
  CHECK(back.dimensions() == std::vector<double>{0.04, 0.05, 0.06});
  CHECK(back.pose().position().x() == 0.61);
  CHECK(back.pose().orientation().z() == std::sqrt(0.5));
  CHECK(back.latency() == 0.035);
}
