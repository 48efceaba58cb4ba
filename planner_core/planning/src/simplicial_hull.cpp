// Beneath–beyond convex hull on joggled points; see simplicial_hull.hpp.
#include "planner/simplicial_hull.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace graspd::planner {

namespace {

// Deterministic perturbation in [−1, 1) (a 64-bit LCG), so the same input gives the same hull.
double joggleValue(std::uint64_t& state) {
  state = state * 6364136223846793005ULL + 1442695040888963407ULL;
  return static_cast<double>(state >> 11) * (2.0 / 9007199254740992.0) - 1.0;
}

// Unit normal of the hyperplane through six points: the null vector of the 5 × 6 matrix of
// differences, by Gaussian elimination with full pivoting. False if they are affinely dependent.
bool nullVector(Eigen::Matrix<double, 5, 6> m, Vector6& out) {
  int col_of[6] = {0, 1, 2, 3, 4, 5};
  for (int r = 0; r < 5; ++r) {
    int br = r, bc = r;
    double best = 0.0;
    for (int i = r; i < 5; ++i)
      for (int j = r; j < 6; ++j)
        if (std::abs(m(i, j)) > best) best = std::abs(m(i, j)), br = i, bc = j;
    if (best < 1e-300) return false;
    m.row(r).swap(m.row(br));
    m.col(r).swap(m.col(bc));
    std::swap(col_of[r], col_of[bc]);
    for (int i = r + 1; i < 5; ++i) {
      const double f = m(i, r) / m(r, r);
      if (f != 0.0) m.row(i).tail(6 - r) -= f * m.row(r).tail(6 - r);
    }
  }
  // Free variable: the last (pivoted) column; back-substitute the others.
  double x[6];
  x[5] = 1.0;
  for (int r = 4; r >= 0; --r) {
    double s = m(r, 5) * x[5];
    for (int j = r + 1; j < 5; ++j) s += m(r, j) * x[j];
    x[r] = -s / m(r, r);
  }
  for (int j = 0; j < 6; ++j) out[col_of[j]] = x[j];
  const double norm = out.norm();
  if (!(norm > 0.0) || !std::isfinite(norm)) return false;
  out /= norm;
  return true;
}

}  // namespace

bool SimplicialHull::hyperplane(Facet& f) const {
  Eigen::Matrix<double, 5, 6> m;
  const Vector6 base = points_.col(f.vertices[0]);
  for (int r = 0; r < 5; ++r) m.row(r) = (points_.col(f.vertices[r + 1]) - base).transpose();
  if (!nullVector(m, f.normal)) return false;
  f.offset = -f.normal.dot(base);
  if (f.normal.dot(interior_) + f.offset > 0.0) {
    f.normal = -f.normal;
    f.offset = -f.offset;
  }
  return true;
}

void SimplicialHull::pencilHyperplane(const Facet& visible, const Facet& hidden, const Vector6& p,
                                      Facet& h) const {
  // The new facet contains the ridge shared by `visible` and `hidden`, so its hyperplane is in
  // their pencil: H = |H_hidden(p)|·H_visible + H_visible(p)·H_hidden vanishes at p and, as a
  // non-negative combination of two outward half-spaces, keeps the interior negative.
  // Ill-conditioned when the two are nearly parallel (joggled coplanar facets): then solve.
  const double cos_angle = visible.normal.dot(hidden.normal);
  if (cos_angle > 1.0 - 1e-6) {
    hyperplane(h);
    return;
  }
  const double a = -(hidden.normal.dot(p) + hidden.offset);
  const double b = visible.normal.dot(p) + visible.offset;
  Vector6 n = a * visible.normal + b * hidden.normal;
  double off = a * visible.offset + b * hidden.offset;
  const double norm = n.norm();
  h.normal = n / norm;
  h.offset = off / norm;
}

bool SimplicialHull::initialSimplex(int simplex[7]) {
  // Greedy: each next vertex is the point farthest from the affine hull of those chosen.
  const int n = static_cast<int>(points_.cols());
  Eigen::Matrix<double, 6, 6> basis;  // orthonormal directions of the chosen affine hull
  int dim = 0;
  simplex[0] = 0;
  for (int j = 1; j < n; ++j)
    if (points_.col(j).norm() > points_.col(simplex[0]).norm()) simplex[0] = j;
  const double scale = points_.cwiseAbs().maxCoeff();
  for (int k = 1; k < 7; ++k) {
    double best = -1.0;
    Vector6 best_dir = Vector6::Zero();
    for (int j = 0; j < n; ++j) {
      Vector6 d = points_.col(j) - points_.col(simplex[0]);
      for (int b = 0; b < dim; ++b) d -= basis.col(b).dot(d) * basis.col(b);
      if (d.norm() > best) best = d.norm(), best_dir = d, simplex[k] = j;
    }
    if (best < 1e-7 * scale) return false;
    basis.col(dim++) = best_dir / best;
  }
  return true;
}

bool SimplicialHull::compute(const Matrix6X& input) {
  facets_.clear();
  full_dimensional_ = false;
  const int n = static_cast<int>(input.cols());
  if (n < 7 || n > kMaxPoints) return false;
  const double scale = std::max(input.cwiseAbs().maxCoeff(), 1e-300);
  points_ = input;
  std::uint64_t state = 0x9E3779B97F4A7C15ULL;
  for (int j = 0; j < n; ++j)
    for (int r = 0; r < 6; ++r) points_(r, j) += kJoggle * scale * joggleValue(state);

  int simplex[7];
  if (!initialSimplex(simplex)) return false;
  interior_.setZero();
  for (int k = 0; k < 7; ++k) interior_ += points_.col(simplex[k]) / 7.0;
  facets_.reserve(160 * n);  // beneath–beyond creates ~100 facets per point here
  for (int k = 0; k < 7; ++k) {
    Facet f{};
    int slot = 0;
    for (int j = 0; j < 7; ++j) {
      if (j == k) continue;
      f.vertices[slot] = simplex[j];
      f.neighbors[slot] = j;  // the facet that omits simplex[j] shares all of ours but simplex[j]
      f.mask |= std::uint64_t{1} << simplex[j];
      ++slot;
    }
    f.alive = true;
    if (!hyperplane(f)) return false;
    facets_.push_back(f);
  }
  std::uint64_t used = 0;
  for (int k = 0; k < 7; ++k) used |= std::uint64_t{1} << simplex[k];
  alive_.clear();
  for (int k = 0; k < 7; ++k) alive_.push_back(k);
  // Far points first: they are hull vertices and swallow the near ones, so fewer facets are made
  // and destroyed on the way.
  order_.clear();
  for (int j = 0; j < n; ++j)
    if (!(used >> j & 1)) order_.push_back(j);
  std::sort(order_.begin(), order_.end(), [&](int a, int b) {
    return (points_.col(a) - interior_).squaredNorm() > (points_.col(b) - interior_).squaredNorm();
  });
  for (const int j : order_) insert(j);
  full_dimensional_ = true;
  return true;
}

void SimplicialHull::insert(int point) {
  const Vector6 p = points_.col(point);
  visible_.clear();
  is_visible_.resize(facets_.size());
  for (const int f : alive_) {
    const bool visible = facets_[f].normal.dot(p) + facets_[f].offset > 0.0;
    is_visible_[f] = visible;
    if (visible) visible_.push_back(f);
  }
  if (visible_.empty()) return;  // inside the current hull

  // One new facet per horizon ridge: the visible facet's vertices with `point` in the slot of
  // the vertex the ridge omits, so slot k of the new facet faces the old neighbour.
  created_.clear();
  for (const int f : visible_) {
    for (int k = 0; k < 6; ++k) {
      const int g = facets_[f].neighbors[k];
      if (is_visible_[g]) continue;
      Facet h = facets_[f];
      h.mask = (h.mask & ~(std::uint64_t{1} << h.vertices[k])) | (std::uint64_t{1} << point);
      h.vertices[k] = point;
      h.neighbors[k] = g;
      h.alive = true;
      pencilHyperplane(facets_[f], facets_[g], p, h);
      const int id = static_cast<int>(facets_.size());
      is_visible_.push_back(0);
      for (int s = 0; s < 6; ++s)
        if (facets_[g].neighbors[s] == f) facets_[g].neighbors[s] = id;
      facets_.push_back(h);
      created_.push_back(id);
    }
  }
  for (const int f : visible_) facets_[f].alive = false;
  std::erase_if(alive_, [&](int f) { return !facets_[f].alive; });
  alive_.insert(alive_.end(), created_.begin(), created_.end());

  // New facets meet each other along ridges through `point`: pair them by vertex mask in an
  // open-addressing table (every such ridge is shared by exactly two new facets).
  const std::size_t wanted = 10 * created_.size() + 1;
  int bits = 4;
  while ((std::size_t{1} << bits) < wanted) ++bits;
  ridges_.assign(std::size_t{1} << bits, RidgeKey{0, -1, -1});
  const std::size_t slots_mask = (std::size_t{1} << bits) - 1;
  for (const int id : created_) {
    const Facet& h = facets_[id];
    for (int s = 0; s < 6; ++s) {
      if (h.vertices[s] == point) continue;
      const std::uint64_t key = h.mask & ~(std::uint64_t{1} << h.vertices[s]);
      std::size_t slot = static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ULL) >> (64 - bits));
      while (ridges_[slot].mask != 0 && ridges_[slot].mask != key) slot = (slot + 1) & slots_mask;
      if (ridges_[slot].mask == key) {
        facets_[id].neighbors[s] = ridges_[slot].facet;
        facets_[ridges_[slot].facet].neighbors[ridges_[slot].slot] = id;
      } else {
        ridges_[slot] = {key, id, s};
      }
    }
  }
}

std::vector<const SimplicialHull::Facet*> SimplicialHull::facets() const {
  std::vector<const Facet*> out;
  for (const Facet& f : facets_)
    if (f.alive) out.push_back(&f);
  return out;
}

int SimplicialHull::facetCount() const {
  return static_cast<int>(
      std::count_if(facets_.begin(), facets_.end(), [](const Facet& f) { return f.alive; }));
}

double SimplicialHull::largestOffset() const {
  if (!full_dimensional_) return std::numeric_limits<double>::infinity();
  double worst = -std::numeric_limits<double>::infinity();
  for (const Facet& f : facets_)
    if (f.alive) worst = std::max(worst, f.offset);
  return worst;
}

double SimplicialHull::epsilon() const {
  const double worst = largestOffset();
  return worst < 0.0 ? -worst : 0.0;
}

}  // namespace graspd::planner
