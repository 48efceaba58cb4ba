// Bad input gets InvalidInput naming the field, never a crash or a silent number.
#include <catch2/catch.hpp>

#include <limits>

#include "planner/force_closure.hpp"
#include "planner/primitive_wrenches.hpp"
#include "planner/q_set.hpp"
#include "planner_online/invalid_input.hpp"

using namespace graspd::planner;

namespace {
const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

std::vector<Contact> goodContacts() {
  return {{Vector3(0.05, 0, 0), Vector3(-1, 0, 0)},
          {Vector3(-0.05, 0, 0), Vector3(1, 0, 0)},
          {Vector3(0, 0.05, 0), Vector3(0, -1, 0)}};
}

void requireFieldError(const std::vector<Contact>& contacts, const WrenchSpaceOptions& options,
                       const std::string& field, const std::string& fragment) {
  try {
    buildPrimitiveWrenches(contacts, options);
    FAIL("expected InvalidInput for " << field);
  } catch (const InvalidInput& e) {
    REQUIRE(e.field() == field);
    REQUIRE_THAT(e.what(), Catch::Contains(fragment));
  }
}
}  // namespace

TEST_CASE("non-finite coordinates and zero normals name the contact field") {
  WrenchSpaceOptions options;
  auto contacts = goodContacts();
  contacts[1].position.y() = kNaN;
  requireFieldError(contacts, options, "contacts[1].position", "finite");
  contacts = goodContacts();
  contacts[2].normal = Vector3(0, kInf, 0);
  requireFieldError(contacts, options, "contacts[2].normal", "finite");
  contacts = goodContacts();
  contacts[0].normal = Vector3::Zero();
  requireFieldError(contacts, options, "contacts[0].normal", "non-zero");
}

TEST_CASE("friction, cone edges, centre, torque scale and torsion are range checked") {
  const auto contacts = goodContacts();
  WrenchSpaceOptions options;
  options.friction = 0.0;
  requireFieldError(contacts, options, "friction", "> 0");
  options.friction = -0.2;
  requireFieldError(contacts, options, "friction", "> 0");
  options.friction = kNaN;
  requireFieldError(contacts, options, "friction", "finite");
  options = WrenchSpaceOptions{};
  options.cone_edges = 2;
  requireFieldError(contacts, options, "cone_edges", "at least 3");
  options = WrenchSpaceOptions{};
  options.center = Vector3(0, kNaN, 0);
  requireFieldError(contacts, options, "center", "finite");
  options = WrenchSpaceOptions{};
  options.torque_scale = 0.0;
  requireFieldError(contacts, options, "torque_scale", "> 0");
  options = WrenchSpaceOptions{};
  options.model = ContactModel::SoftFinger;
  requireFieldError(contacts, options, "torsion", "soft_finger");
}

TEST_CASE("no contact is an error, fewer than force closure needs is a grasp to measure") {
  WrenchSpaceOptions options;
  requireFieldError({}, options, "contacts", "at least one contact");
  // Two hard fingers and three frictionless ones cannot force-close, but their wrenches are
  // what d_Q⁺ measures: built, one cone per contact, and the rank + LP test says "not closed".
  auto two = goodContacts();
  two.pop_back();
  CHECK(buildPrimitiveWrenches(two, options).size() == 2 * options.cone_edges);
  CHECK_FALSE(forceClosureByRankAndLp(two, options).forceClosed());
  options.model = ContactModel::Frictionless;
  CHECK(buildPrimitiveWrenches(goodContacts(), options).size() == 3);
  CHECK_FALSE(forceClosureByRankAndLp(goodContacts(), options).forceClosed());
  options.model = ContactModel::SoftFinger;
  options.torsion = 0.01;
  CHECK_FALSE(forceClosureByRankAndLp({two[0]}, options).forceClosed());
}

TEST_CASE("a Q set without the origin in its interior is rejected") {
  Matrix6X q = QSet::regularSimplex().vertices();
  REQUIRE_NOTHROW(QSet::fromVertices(q));
  Matrix6X shifted = q.colwise() + Vector6::Constant(1.0);  // origin outside
  REQUIRE_THROWS_WITH(QSet::fromVertices(shifted, "q_set"),
                      Catch::Contains("q_set") && Catch::Contains("interior"));
  Matrix6X flat = q;
  flat.row(5).setZero();  // origin in a 5-D face: not interior
  REQUIRE_THROWS_WITH(QSet::fromVertices(flat), Catch::Contains("interior"));
  const Vector6 first = q.col(0);
  Matrix6X on_boundary = q.colwise() - first;  // vertex 0 moves onto the origin
  REQUIRE_THROWS_AS(QSet::fromVertices(on_boundary), InvalidInput);
  Matrix6X few = q.leftCols(6);
  REQUIRE_THROWS_WITH(QSet::fromVertices(few), Catch::Contains("at least 7"));
  Matrix6X nan = q;
  nan(2, 3) = kNaN;
  REQUIRE_THROWS_WITH(QSet::fromVertices(nan), Catch::Contains("finite"));
}
