// Deviated-contact quality D′ and the task check; see deviated_quality.hpp.
#include "planner/deviated_quality.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace graspd::planner {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

// Facet indices involving each column of W.
std::vector<std::vector<int>> facetsOfWrench(const std::vector<FacetPlane>& facets,
                                             int wrench_count) {
  std::vector<std::vector<int>> out(wrench_count);
  for (int k = 0; k < static_cast<int>(facets.size()); ++k)
    for (const int v : facets[k].vertices) out[v].push_back(k);
  return out;
}

// Primitive wrenches of the deviated contacts of contact i, with the nominal torque scale and
// centre (so they live in the same wrench space).
Matrix6X deviatedWrenches(const std::vector<Contact>& points, const PrimitiveWrenches& nominal,
                          const WrenchSpaceOptions& options) {
  WrenchSpaceOptions same = options;
  same.center = nominal.center;
  const int per = nominal.size() / nominal.contact_count;
  Matrix6X w(6, per * points.size());
  for (std::size_t s = 0; s < points.size(); ++s) {
    w.middleCols(per * s, per) = contactWrenches(points[s], same, nominal.torque_scale);
  }
  return w;
}

}  // namespace

std::vector<FacetPlane> facetPlanes(const WrenchHull& hull) {
  std::vector<FacetPlane> out(hull.facetCount());
  for (int f = 0; f < hull.facetCount(); ++f) {
    out[f].normal = hull.normals.col(f);
    out[f].distance = -hull.offsets[f];
    out[f].vertices = hull.facet_vertices[f];
  }
  return out;
}

std::vector<FacetPlane> facetPlanes(const SimplicialHull& hull) {
  const auto facets = hull.facets();
  std::vector<FacetPlane> out;
  out.reserve(facets.size());
  for (const SimplicialHull::Facet* f : facets) {
    FacetPlane p;
    p.normal = f->normal;
    p.distance = -f->offset;
    p.vertices.assign(f->vertices, f->vertices + 6);
    out.push_back(std::move(p));
  }
  return out;
}

Eigen::MatrixXd deviatedQualityTerms(const PrimitiveWrenches& nominal,
                                     const std::vector<FacetPlane>& facets,
                                     const std::vector<std::vector<Contact>>& deviated,
                                     const WrenchSpaceOptions& options, ZoneRule rule) {
  const auto involving = facetsOfWrench(facets, nominal.size());
  const int per = nominal.size() / nominal.contact_count;
  const int points = deviated.empty() ? 0 : static_cast<int>(deviated[0].size());
  Eigen::MatrixXd terms = Eigen::MatrixXd::Constant(nominal.contact_count, points, kInf);
  for (int i = 0; i < nominal.contact_count; ++i) {
    const Matrix6X w = deviatedWrenches(deviated[i], nominal, options);
    for (int s = 0; s < points; ++s) {
      // Reach of each edge j: how far the facets through w_ij may be pushed with w_sj beyond them.
      double combined = rule == ZoneRule::EveryWrench ? kInf : -kInf;
      for (int j = 0; j < per; ++j) {
        const Vector6 wsj = w.col(per * s + j);
        double reach = kInf;
        for (const int k : involving[per * i + j])
          reach = std::min(reach, facets[k].normal.dot(wsj));
        combined =
            rule == ZoneRule::EveryWrench ? std::min(combined, reach) : std::max(combined, reach);
      }
      terms(i, s) = combined;
    }
  }
  return terms;
}

double deviatedQuality(const PrimitiveWrenches& nominal, const std::vector<FacetPlane>& facets,
                       const std::vector<std::vector<Contact>>& deviated,
                       const WrenchSpaceOptions& options, ZoneRule rule) {
  const Eigen::MatrixXd terms = deviatedQualityTerms(nominal, facets, deviated, options, rule);
  return terms.size() ? terms.minCoeff() : kInf;
}

Eigen::MatrixXd taskMarginTerms(const PrimitiveWrenches& nominal,
                                const std::vector<FacetPlane>& facets,
                                const std::vector<std::vector<Contact>>& deviated,
                                const WrenchSpaceOptions& options, const Matrix6X& task_wrenches,
                                ZoneRule rule) {
  const auto involving = facetsOfWrench(facets, nominal.size());
  const int per = nominal.size() / nominal.contact_count;
  const int points = deviated.empty() ? 0 : static_cast<int>(deviated[0].size());
  // D_k: how far facet k must stay from the origin to keep every task wrench inside — one
  // matrix product for all facets (F × 6 times 6 × T), then the largest per facet.
  Eigen::MatrixXd normals(facets.size(), 6);
  for (std::size_t k = 0; k < facets.size(); ++k) normals.row(k) = facets[k].normal.transpose();
  const Eigen::VectorXd required = (normals * task_wrenches).rowwise().maxCoeff();
  Eigen::MatrixXd terms = Eigen::MatrixXd::Constant(nominal.contact_count, points, kInf);
  for (int i = 0; i < nominal.contact_count; ++i) {
    const Matrix6X w = deviatedWrenches(deviated[i], nominal, options);
    for (int j = 0; j < per; ++j) {
      for (const int k : involving[per * i + j]) {
        const Vector6& n = facets[k].normal;
        for (int s = 0; s < points; ++s) {
          // Every-wrench rule: w_sj against the facets through its own nominal edge; the
          // printed rule: the best edge of the deviated point.
          const double r = rule == ZoneRule::EveryWrench
                               ? n.dot(w.col(per * s + j))
                               : (n.transpose() * w.middleCols(per * s, per)).maxCoeff();
          terms(i, s) = std::min(terms(i, s), r - required[k]);
        }
      }
    }
  }
  return terms;
}

TaskRobustness taskRobustness(const PrimitiveWrenches& nominal,
                              const std::vector<FacetPlane>& facets,
                              const std::vector<std::vector<Contact>>& deviated,
                              const WrenchSpaceOptions& options, const Matrix6X& task_wrenches,
                              ZoneRule rule) {
  const Eigen::MatrixXd terms =
      taskMarginTerms(nominal, facets, deviated, options, task_wrenches, rule);
  TaskRobustness out;
  out.worst_margin = kInf;
  for (int i = 0; i < terms.rows(); ++i) {
    const double m = terms.row(i).size() ? terms.row(i).minCoeff() : kInf;
    if (m < out.worst_margin) {
      out.worst_margin = m;
      out.worst_contact = i;
    }
  }
  out.holds = out.worst_margin >= 0.0;
  return out;
}

double contactDeviationRadius(const Eigen::Matrix3Xd& jacobian, double joint_error) {
  const int n = static_cast<int>(jacobian.cols());
  double best = 0.0;
  for (int pattern = 0; pattern < (1 << n); ++pattern) {
    Eigen::VectorXd s(n);
    for (int k = 0; k < n; ++k) s[k] = (pattern >> k & 1) ? joint_error : -joint_error;
    best = std::max(best, (jacobian * s).norm());
  }
  return best;
}

std::vector<Contact> deviatedContacts(const ObjectShape& shape, const Vector3& p, double radius,
                                      int count) {
  const Vector3 n = shape.outwardNormal(p);
  const ContactFrame frame = ContactFrame::fromNormal(-n);
  std::vector<Contact> out;
  for (int s = 0; s < count; ++s) {
    const double a = 2.0 * std::numbers::pi * s / count;
    const Vector3 q =
        shape.project(p + radius * (std::cos(a) * frame.tangent + std::sin(a) * frame.bitangent));
    out.push_back({q, -shape.outwardNormal(q)});
  }
  return out;
}

}  // namespace graspd::planner
