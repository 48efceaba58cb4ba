// The fingertip's contact sphere (see the header).
#include "mocks/fingertip_sphere.hpp"

namespace graspd::mocks {

Vector3 fingertipSphereCentre(const config::HandConfig& hand, int finger, double contact_radius) {
  const Vector3& tip = hand.model.fingers[static_cast<std::size_t>(finger)].tip;
  return hand.fingertip_cloud ? Vector3(tip - contact_radius * online::padNormalAt(*hand.fingertip_cloud, tip)) : tip;
}

}  // namespace graspd::mocks
