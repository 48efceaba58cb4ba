// Random grasp generators for property tests.
#include "support/random_grasps.hpp"

namespace graspd::testing {

using online::Contact;
using online::Vector3;

Vector3 randomUnitVector(std::mt19937& rng) {
  std::normal_distribution<double> normal(0.0, 1.0);
  Vector3 v;
  do {
    v = Vector3(normal(rng), normal(rng), normal(rng));
  } while (v.norm() < 1e-6);
  return v.normalized();
}

std::vector<Contact> randomEllipsoidContacts(std::mt19937& rng, int count, const Vector3& axes) {
  std::vector<Contact> contacts;
  for (int i = 0; i < count; ++i) {
    const Vector3 u = randomUnitVector(rng);
    const Vector3 p = axes.cwiseProduct(u);
    // Outward normal of x²/a² + … = 1 is ∇ = (x/a², …); the contact normal points inward.
    const Vector3 outward = p.cwiseQuotient(axes.cwiseProduct(axes)).normalized();
    contacts.push_back({p, -outward});
  }
  return contacts;
}

online::Matrix6X crossPolytope(double r) {
  online::Matrix6X w = online::Matrix6X::Zero(6, 12);
  for (int i = 0; i < 6; ++i) {
    w(i, 2 * i) = r;
    w(i, 2 * i + 1) = -r;
  }
  return w;
}

}  // namespace graspd::testing
