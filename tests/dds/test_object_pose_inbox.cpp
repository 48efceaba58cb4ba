// graspd/object_pose as graspd keeps it (dds/object_pose_inbox.hpp): every hostile sample refused
// by its field on arrival; the newest sample is the one that counts, refused or not; a goal takes
// it only while its latency and its time at graspd stay within dds.object_pose_max_age, by the
// clock's nanosecond; the checked object is the sample's, converted (shape, dimensions, pose).
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <string>

#include "dds/object_pose_inbox.hpp"
#include "planner_online/invalid_input.hpp"

using graspd::dds::ObjectPoseInbox;

namespace {

constexpr std::int64_t kSecond = 1'000'000'000;

// The seed's cylinder (r 25 mm, h 100 mm) lying at (0.6, 0, 0.025) m, seen 40 ms ago.
graspd::ObjectPoseSample cylinder() {
  graspd::ObjectPoseSample s;
  s.source("camera-1");
  s.shape(graspd::SHAPE_CYLINDER);
  s.dimensions({0.025, 0.1});
  s.pose().position().x(0.6);
  s.pose().position().z(0.025);
  s.pose().orientation().w(std::cos(M_PI / 4));  // 90° about x: the axis along y
  s.pose().orientation().x(std::sin(M_PI / 4));
  s.latency(0.04);
  return s;
}

std::string refusalOf(graspd::ObjectPoseSample s) {
  ObjectPoseInbox inbox(1.0);
  return inbox.offer(s, 0);
}

}  // namespace

TEST_CASE("A graspd/object_pose sample becomes the object it describes", "[dds]") {
  const graspd::sequencer::ObservedObject o = graspd::dds::observedObject(cylinder());
  CHECK(o.source == "camera-1");
  const auto& d = std::get<graspd::config::CylinderDimensions>(o.dimensions);
  CHECK(d.radius == 0.025);
  CHECK(d.height == 0.1);
  CHECK(o.pose.translation().isApprox(Eigen::Vector3d(0.6, 0.0, 0.025), 1e-15));
  // 90° about x takes {O}'s z, the cylinder's axis, to −y of {W}: R_x(90°)·e_z = (0, −sin 90°, cos 90°).
  CHECK((o.pose.linear() * Eigen::Vector3d::UnitZ() - Eigen::Vector3d(0, -1, 0)).norm() < 1e-12);
  CHECK(o.age == 0.04);
}

TEST_CASE("Hostile graspd/object_pose samples are refused on arrival, each by its field", "[dds]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  graspd::ObjectPoseSample s = cylinder();
  auto expect = [](graspd::ObjectPoseSample sample, const std::string& field, const std::string& words) {
    const std::string refusal = refusalOf(std::move(sample));
    INFO(refusal);
    CHECK(refusal.rfind(field + ":", 0) == 0);
    CHECK_THAT(refusal, Catch::Contains(words));
  };
  s = cylinder(); s.source(""); expect(s, "source", "1 … 64 bytes");
  s = cylinder(); s.source(std::string(65, 'c')); expect(s, "source", "got 65");
  s = cylinder(); s.source("cam\x1b[2J"); expect(s, "source", "printable");
  s = cylinder(); s.shape(static_cast<graspd::ObjectShape>(9)); expect(s, "shape", "unknown shape 9");
  s = cylinder(); s.dimensions({0.025}); expect(s, "dimensions", "expected 2 values (radius, height), got 1");
  s = cylinder(); s.dimensions({0.025, 0.1, 0.3}); expect(s, "dimensions", "got 3");
  s = cylinder(); s.dimensions({0.025, -0.1}); expect(s, "dimensions[1]", "> 0");
  s = cylinder(); s.dimensions({nan, 0.1}); expect(s, "dimensions[0]", "finite");
  s = cylinder(); s.pose().position().y(inf); expect(s, "pose.position", "finite");
  s = cylinder(); s.pose().orientation().w(1.0); expect(s, "pose.orientation", "unit quaternion");
  s = cylinder(); s.pose().orientation().w(0.0); s.pose().orientation().x(0.0); expect(s, "pose.orientation", "unit quaternion");
  s = cylinder(); s.pose().orientation().z(nan); expect(s, "pose.orientation", "unit quaternion");
  s = cylinder(); s.latency(-0.001); expect(s, "latency", "≥ 0");
  s = cylinder(); s.latency(nan); expect(s, "latency", "finite");
  // Within the bound: a quaternion off unit by 1e-7 (a float's rounding) passes.
  s = cylinder();
  s.pose().orientation().w(s.pose().orientation().w() * (1.0 + 1e-7));
  CHECK(refusalOf(s).empty());
}

TEST_CASE("A goal takes the newest graspd/object_pose sample only while it is fresh and was not refused", "[dds]") {
  ObjectPoseInbox inbox(1.0);
  SECTION("none yet") {
    CHECK_THROWS_WITH(inbox.observed(5 * kSecond),
                      Catch::StartsWith("options.pose_source: POSE_FROM_TOPIC: graspd has received no graspd/object_pose sample"));
  }
  SECTION("its age is its latency plus its time at graspd, up to dds.object_pose_max_age to the nanosecond") {
    const std::int64_t t0 = 7 * kSecond;
    REQUIRE(inbox.offer(cylinder(), t0).empty());
    // 0.04 s of latency: 0.96 s at graspd is exactly the bound; a nanosecond more is over it.
    const std::int64_t at_bound = t0 + 960'000'000;
    CHECK(inbox.observed(at_bound).age == Approx(1.0).epsilon(1e-12));
    CHECK(inbox.observed(t0 + kSecond / 2).age == Approx(0.54).epsilon(1e-12));
    try {
      (void)inbox.observed(at_bound + 1000);
      FAIL("a sample 1.000001 s old was taken");
    } catch (const graspd::online::InvalidInput& e) {
      CHECK(e.field() == "options.pose_source");
      CHECK_THAT(e.what(), Catch::Contains("1.000 s old (latency 0.040 s + 0.960 s at graspd), over dds.object_pose_max_age 1.000 s") &&
                               Catch::Contains("\"camera-1\""));
    }
  }
  SECTION("a refused sample is the newest word: the older good one is not used") {
    REQUIRE(inbox.offer(cylinder(), 0).empty());
    graspd::ObjectPoseSample bad = cylinder();
    bad.pose().position().x(std::numeric_limits<double>::quiet_NaN());
    CHECK_FALSE(inbox.offer(bad, kSecond / 10).empty());
    CHECK_THROWS_WITH(inbox.observed(kSecond / 5),
                      Catch::Contains("the newest graspd/object_pose sample (from \"camera-1\") was refused: pose.position"));
    CHECK(inbox.received() == 2);
    CHECK(inbox.refused() == 1);
    // The next good sample is taken again, with its own pose.
    graspd::ObjectPoseSample moved = cylinder();
    moved.pose().position().x(0.61);
    REQUIRE(inbox.offer(moved, kSecond / 5).empty());
    CHECK(inbox.observed(kSecond / 4).pose.translation().x() == 0.61);
  }
  SECTION("what the status shows of the newest sample: its source, its age now and its refusal") {
    CHECK(inbox.newestAge(kSecond) == -1.0);  // none yet
    REQUIRE(inbox.offer(cylinder(), 3 * kSecond).empty());
    CHECK(inbox.newestAge(3 * kSecond + kSecond / 2) == Approx(0.54).epsilon(1e-12));  // 0.04 s latency + 0.5 s
    CHECK(inbox.newestSource() == "camera-1");
    CHECK(inbox.newestRefusal().empty());
    graspd::ObjectPoseSample bad = cylinder();
    bad.latency(-1.0);
    (void)inbox.offer(bad, 4 * kSecond);
    CHECK(inbox.newestAge(4 * kSecond + kSecond / 5) == Approx(0.2).epsilon(1e-12));  // its time at graspd alone
    CHECK_THAT(inbox.newestRefusal(), Catch::StartsWith("latency:"));
  }
  SECTION("a refused source is escaped in the refusal, not passed on") {
    graspd::ObjectPoseSample bad = cylinder();
    bad.source("cam\x1b[2J");
    (void)inbox.offer(bad, 0);
    try {
      (void)inbox.observed(1);
      FAIL("a refused sample was taken");
    } catch (const graspd::online::InvalidInput& e) {
      CHECK(std::string(e.what()).find('\x1b') == std::string::npos);
    }
    CHECK(inbox.newestSource().find('\x1b') == std::string::npos);
  }
}
