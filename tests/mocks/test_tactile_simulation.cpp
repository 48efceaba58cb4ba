// The simulated sheet against the tactile geometry: a contact on the fingertip shows up where
// planner_online's centre of force finds it, with a load proportional to the force.
#include <catch2/catch.hpp>

#include "mocks/tactile_simulation.hpp"
#include "support/mock_world_config.hpp"

using namespace graspd;

TEST_CASE("The sheet shows a contact at the centre of force the online code computes", "[mocks][tactile]") {
  const mocks::WorldConfig config = testing::privateWorldConfig();
  mocks::TactileSimulationSettings settings = config.tactile;
  settings.noise = 0.0;
  settings.counts_per_newton = 25.0;  // a gain that keeps 2 N unsaturated, so the load is exact
  mocks::TactileSimulation sheet(*config.hand.fingertip_cloud, settings);
  const online::FingertipMap map(*config.hand.fingertip_cloud);
  const online::TactileGeometry geometry;
  for (const auto& [ax, ay, tolerance] : {std::tuple{1.5, 1.5, 0.4e-3}, std::tuple{1.0, 2.0, 1.2e-3}, std::tuple{2.0, 1.0, 1.2e-3}}) {
    // The cloud node under array position (ax, ay) pitches, as the eq. 6.1 map gives it.
    const double x = ax * geometry.pitch_x, y = ay * geometry.pitch_y;
    const Eigen::Vector3d point = map.nodePosition(map.nodeFor(x, y));
    sheet.beginFrame();
    sheet.addContact(2, point, 2.0);
    sheet.endFrame();
    const auto& sensels = sheet.sensels();
    std::array<std::uint8_t, 16> region{};
    const auto& r = settings.regions[2];
    for (int j = 0; j < 4; ++j)
      for (int i = 0; i < 4; ++i) region[static_cast<std::size_t>(4 * j + i)] = sensels[static_cast<std::size_t>((r.row0 + j) * settings.cols + r.col0 + i)];
    const auto centre = online::centreOfForce(region, 0, geometry);
    REQUIRE(centre.valid);
    INFO("array (" << ax << ", " << ay << ") pitches: centroid (" << centre.x << ", " << centre.y << ")");
    // Off-centre, the 4 × 4 window cuts the Gaussian and pulls the centroid inwards: a bound.
    CHECK(std::hypot(centre.x - x, centre.y - y) < tolerance);
    // Load: gain × force, less up to 0.5 of rounding per sensel.
    CHECK(centre.load == Approx(settings.counts_per_newton * 2.0).margin(8.0));
    // Nothing on the other fingertips.
    for (int f : {0, 1, 3, 4}) {
      const auto& other = settings.regions[static_cast<std::size_t>(f)];
      for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i) CHECK(sensels[static_cast<std::size_t>((other.row0 + j) * settings.cols + other.col0 + i)] == 0);
    }
  }
}
