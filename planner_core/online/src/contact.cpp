// Contact models, contact frames and contact validation.
#include "planner_online/contact.hpp"

#include <cmath>

#include "planner_online/invalid_input.hpp"

namespace graspd::online {

std::string_view toString(ContactModel model) {
  switch (model) {
    case ContactModel::Frictionless:
      return "frictionless";
    case ContactModel::HardFinger:
      return "hard_finger";
    case ContactModel::SoftFinger:
      return "soft_finger";
  }
  return "unknown";
}

ContactModel parseContactModel(std::string_view text, const std::string& field) {
  if (text == "frictionless") return ContactModel::Frictionless;
  if (text == "hard_finger") return ContactModel::HardFinger;
  if (text == "soft_finger") return ContactModel::SoftFinger;
  throw InvalidInput(field,
                     "must be one of \"frictionless\", \"hard_finger\", \"soft_finger\", got \"" +
                         std::string(text) + "\"");
}

int transmittedComponents(ContactModel model) {
  switch (model) {
    case ContactModel::Frictionless:
      return 1;
    case ContactModel::HardFinger:
      return 3;
    case ContactModel::SoftFinger:
      return 4;
  }
  return 0;
}

int minimumContactsForForceClosure(ContactModel model) {
  switch (model) {
    case ContactModel::Frictionless:
      return 7;
    case ContactModel::HardFinger:
      return 3;
    case ContactModel::SoftFinger:
      return 2;
  }
  return 0;
}

ContactFrame ContactFrame::fromNormal(const Vector3& unit_normal) {
  // Project a global axis that is far from the normal; |n·x| < cos 45° keeps the projection
  // at least 0.7 long, so the normalisation below is well conditioned.
  const Vector3 axis =
      std::abs(unit_normal.x()) < std::sqrt(0.5) ? Vector3::UnitX() : Vector3::UnitY();
  ContactFrame frame;
  frame.normal = unit_normal;
  frame.tangent = (axis - axis.dot(unit_normal) * unit_normal).normalized();
  frame.bitangent = unit_normal.cross(frame.tangent);
  return frame;
}

Matrix3 ContactFrame::rotation() const {
  Matrix3 r;
  r.col(0) = normal;
  r.col(1) = tangent;
  r.col(2) = bitangent;
  return r;
}

std::vector<Contact> validateContacts(const std::vector<Contact>& contacts) {
  std::vector<Contact> checked = contacts;
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    const std::string prefix = "contacts[" + std::to_string(i) + "]";
    if (!contacts[i].position.allFinite()) {
      throw InvalidInput(prefix + ".position", "must be three finite numbers (m)");
    }
    if (!contacts[i].normal.allFinite()) {
      throw InvalidInput(prefix + ".normal", "must be three finite numbers");
    }
    const double length = contacts[i].normal.norm();
    if (!(length > 1e-12)) {
      throw InvalidInput(prefix + ".normal", "must be a non-zero vector pointing into the object");
    }
    checked[i].normal = contacts[i].normal / length;
  }
  return checked;
}

}  // namespace graspd::online
