// SVG drawing of a plan; see plan_svg.hpp.
#include "plan_svg.hpp"

#include <algorithm>
#include <cstdio>
#include <ostream>
#include <string>

#include "planner/independent_contact_regions.hpp"

namespace graspd::graspctl {

using namespace graspd::planner;

namespace {

constexpr double kView = 320.0;   // px, one view's square
constexpr double kMargin = 30.0;  // px around and between views
constexpr double kTitle = 24.0;   // px above each view

struct View {
  const char* title;
  int a, b;   // the {O} axes drawn right and up
  double x0;  // left edge of the view, px
};

// Andrew's monotone chain: the convex hull of 2-D points, counter-clockwise.
std::vector<Eigen::Vector2d> convexHull(std::vector<Eigen::Vector2d> p) {
  std::sort(p.begin(), p.end(), [](const auto& l, const auto& r) {
    return l.x() < r.x() || (l.x() == r.x() && l.y() < r.y());
  });
  if (p.size() < 3) return p;
  std::vector<Eigen::Vector2d> h(2 * p.size());
  std::size_t k = 0;
  auto cross = [](const auto& o, const auto& a, const auto& b) {
    return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
  };
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(h[k - 2], h[k - 1], p[i - 1]) <= 0) --k;
    h[k++] = p[i - 1];
  }
  h.resize(k - 1);
  return h;
}

class Canvas {
 public:
  Canvas(std::ostream& out, double half_extent) : out_(out), scale_(kView / (2 * half_extent)) {}

  Eigen::Vector2d px(const View& v, const Eigen::Vector3d& p) const {
    return {v.x0 + kView / 2 + scale_ * p[v.a], kMargin + kTitle + kView / 2 - scale_ * p[v.b]};
  }
  void polygon(const View& v, const std::vector<Eigen::Vector3d>& points, const char* style) {
    std::vector<Eigen::Vector2d> flat;
    for (const Eigen::Vector3d& p : points) flat.push_back(px(v, p));
    out_ << "<polygon points=\"";
    for (const auto& q : convexHull(flat)) out_ << q.x() << ',' << q.y() << ' ';
    out_ << "\" style=\"" << style << "\"/>\n";
  }
  void polyline(const View& v, const std::vector<Eigen::Vector3d>& points, const char* style) {
    out_ << "<polyline points=\"";
    for (const Eigen::Vector3d& p : points) {
      const auto q = px(v, p);
      out_ << q.x() << ',' << q.y() << ' ';
    }
    out_ << "\" style=\"" << style << "\"/>\n";
  }
  void dot(const View& v, const Eigen::Vector3d& p, double r, const char* style) {
    const auto q = px(v, p);
    out_ << "<circle cx=\"" << q.x() << "\" cy=\"" << q.y() << "\" r=\"" << r << "\" style=\""
         << style << "\"/>\n";
  }
  void text(double x, double y, const std::string& s, const char* style = "font-size:15px") {
    out_ << "<text x=\"" << x << "\" y=\"" << y << "\" style=\"font-family:sans-serif;" << style
         << "\">" << s << "</text>\n";
  }

 private:
  std::ostream& out_;
  double scale_;
};

constexpr const char* kObject = "fill:#d9e6f2;stroke:#4a6d8c;stroke-width:1.5";
constexpr const char* kPalm = "fill:#f2e3c9;stroke:#8c6d3f;stroke-width:1.5;fill-opacity:0.8";
constexpr const char* kLink =
    "fill:none;stroke:#5a4632;stroke-width:5;stroke-linejoin:round;"
    "stroke-linecap:round;stroke-opacity:0.85";
constexpr const char* kIcr = "fill:#3c9d4e;fill-opacity:0.55";
constexpr const char* kDeviated = "fill:#f39c12;stroke:#7f4f00;stroke-width:0.8";
constexpr const char* kContact = "fill:#d62728;stroke:#000;stroke-width:1";

}  // namespace

void writePlanSvg(const config::PlanRequest& request, const PlannedGrasp& plan, std::ostream& out) {
  const planner::ObjectShape& shape = *request.object.model;
  const Eigen::Isometry3d to_object = request.object.pose.inverse();
  HandPosture posture(request.hand.model);
  posture.update(plan.result.final().posture);
  const HandModel& hand = request.hand.model;

  std::vector<std::vector<Eigen::Vector3d>> links, plates;
  double extent = shape.boundingRadius();
  for (int f = 0; f < hand.fingerCount(); ++f) {
    links.push_back(posture.chainPoints(f));
    for (const Eigen::Vector3d& p : links.back()) extent = std::max(extent, p.cwiseAbs().maxCoeff());
  }
  for (const PalmPlate& plate : hand.palm_plates) {
    plates.emplace_back();
    for (const Eigen::Vector3d& c : plate.corners) {
      plates.back().push_back(posture.handPoint(c));
      extent = std::max(extent, plates.back().back().cwiseAbs().maxCoeff());
    }
  }
  extent *= 1.1;

  // ICR of the planned contacts on a surface graph, for the picture.
  const SurfaceGraph graph = discretizeSurface(shape, 96, 64);
  std::vector<int> nodes;
  for (int f = 0; f < hand.fingerCount(); ++f) {
    const Eigen::Vector3d c = to_object * plan.contacts.col(f);
    Eigen::Index best = 0;
    (graph.points.colwise() - c).colwise().squaredNorm().minCoeff(&best);
    nodes.push_back(static_cast<int>(best));
  }
  std::vector<int> icr;
  try {
    const IcrResult regions =
        independentContactRegions(graph, nodes, request.settings.problem.wrench, 0.5);
    for (const auto& region : regions.regions) icr.insert(icr.end(), region.begin(), region.end());
  } catch (const std::exception&) {
    // A posture that is not force closed at the graph's nodes has no regions to draw.
  }

  std::vector<Eigen::Vector3d> outline;
  for (int k = 0; k < graph.points.cols(); ++k) outline.push_back(graph.points.col(k));

  const double width = 3 * kView + 4 * kMargin, height = kView + 2 * kMargin + kTitle + 60;
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
      << "\" viewBox=\"0 0 " << width << ' ' << height << "\">\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  Canvas canvas(out, extent);
  const View views[3] = {{"top: x right, y up", 0, 1, kMargin},
                         {"front: x right, z up", 0, 2, 2 * kMargin + kView},
                         {"side: y right, z up", 1, 2, 3 * kMargin + 2 * kView}};
  for (const View& v : views) {
    out << "<rect x=\"" << v.x0 << "\" y=\"" << kMargin + kTitle << "\" width=\"" << kView
        << "\" height=\"" << kView << "\" style=\"fill:none;stroke:#bbb\"/>\n";
    canvas.text(v.x0, kMargin + kTitle - 8, v.title);
    canvas.polygon(v, outline, kObject);
    for (const auto& plate : plates) canvas.polygon(v, plate, kPalm);
    for (const auto& chain : links) canvas.polyline(v, chain, kLink);
    for (int node : icr) canvas.dot(v, graph.points.col(node), 1.6, kIcr);
    // Deviated points last: 4 mm from their contact they would hide under its marker.
    for (int f = 0; f < plan.contacts.cols(); ++f)
      canvas.dot(v, to_object * plan.contacts.col(f), 5.0, kContact);
    for (const auto& points : plan.deviated)
      for (int s = 0; s < points.cols(); ++s)
        canvas.dot(v, to_object * points.col(s), 2.2, kDeviated);
  }
  const double legend = kMargin + kTitle + kView + 28;
  char summary[240];
  const StageResult& fin = plan.result.final();
  std::snprintf(summary, sizeof summary,
                "%s on the %s, object frame {O}: d_Q = %.4f, %s = %.4f, c = %.0f; each view "
                "spans %.0f mm",
                request.hand_path.substr(request.hand_path.find_last_of('/') + 1).c_str(),
                std::string(request.object.shape()).c_str(), fin.q_distance,
                request.task ? "task margin" : "D'", fin.d_prime, fin.compatibility,
                2 * extent * 1e3);
  canvas.text(kMargin, legend, summary);
  const std::pair<const char*, const char*> keys[] = {{kContact, "contact"},
                                                      {kDeviated, "deviated points"},
                                                      {kIcr, "ICR (Q_r = Q_s / 2)"},
                                                      {kPalm, "palm plates"},
                                                      {kLink, "finger links"}};
  double x = kMargin + 8;
  for (const auto& [style, label] : keys) {
    out << "<circle cx=\"" << x << "\" cy=\"" << legend + 19 << "\" r=\"6\" style=\"" << style
        << "\"/>\n";
    canvas.text(x + 12, legend + 24, label);
    x += 40 + 9.0 * std::string(label).size();
  }
  out << "</svg>\n";
}

}  // namespace graspd::graspctl
