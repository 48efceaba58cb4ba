// Contacts between fingertips and the object: the contact record, the contact models of
// seed §2.3, and the contact frame {C}_i = (n̂, t̂, ô).
//
// Frames and units: positions in the global frame {N}, metres. The normal n̂ is a unit vector
// pointing INTO the object (seed §2.1); t̂ and ô span the tangent plane with n̂ × t̂ = ô, so the
// frame rotation R_i = [n̂ t̂ ô] is a proper rotation.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "planner_online/wrench_types.hpp"

namespace graspd::online {

// Which components of the contact wrench are transmitted (seed §2.3.2).
enum class ContactModel {
  Frictionless,  // point contact without friction: normal force only (1 component)
  HardFinger,    // point contact with friction: full force (3 components)
  SoftFinger,    // hard finger plus the torsional moment about the normal (4 components)
};

std::string_view toString(ContactModel model);
// Parses "frictionless", "hard_finger" or "soft_finger"; throws InvalidInput naming `field`.
ContactModel parseContactModel(std::string_view text, const std::string& field);
// Number of wrench components the model transmits (l_i of seed eq. 2.15).
int transmittedComponents(ContactModel model);
// Fewest contacts with which the model can force-close a rigid body in 3-D:
// 7 frictionless, 3 hard finger (non-collinear), 2 soft finger.
int minimumContactsForForceClosure(ContactModel model);

struct Contact {
  Vector3 position = Vector3::Zero();  // {N}, m
  Vector3 normal = Vector3::UnitZ();   // {N}, unit, into the object
};

// Orthonormal contact frame. The tangent t̂ is the projection of the global x axis onto the
// tangent plane (the y axis when n̂ is within 45° of ±x), so the frame is a deterministic
// function of n̂ alone.
struct ContactFrame {
  Vector3 normal;
  Vector3 tangent;
  Vector3 bitangent;

  // `unit_normal` must have unit length (use validateContacts first for user input).
  static ContactFrame fromNormal(const Vector3& unit_normal);
  // R_i = [n̂ t̂ ô]: maps contact-frame components to {N}.
  Matrix3 rotation() const;
};

// Checks every contact: finite coordinates, non-zero finite normal. Throws InvalidInput with
// field "contacts[i].position" / "contacts[i].normal". Returns the contacts with unit normals.
std::vector<Contact> validateContacts(const std::vector<Contact>& contacts);

}  // namespace graspd::online
