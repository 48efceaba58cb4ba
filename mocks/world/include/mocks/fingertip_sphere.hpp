// The fingertip as both worlds model its contact: a sphere of radius r whose surface passes
// through the chain's tip point (the pad's contact centroid), centred r inside the pad along the
// pad's outward normal there. The normal is the least principal axis of the fingertip cloud's
// nodes within 3 mm of the tip, pointing away from the centroid of the whole (convex) pad.
//
// Frames and units: the fingertip frame (the finger chain's last DH frame), m.
#pragma once

#include "config/hand_config.hpp"
#include "mocks/rigid_object.hpp"

namespace graspd::mocks {

// The sphere's centre for finger `finger` (without a cloud, or a tip off the pad: the tip itself).
Vector3 fingertipSphereCentre(const config::HandConfig& hand, int finger, double contact_radius);

}  // namespace graspd::mocks
