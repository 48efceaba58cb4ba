// qhull adapter for the 6-D wrench hull.
#include "planner/wrench_hull.hpp"

#include "planner/simplicial_hull.hpp"

#include <cstdio>
#include <cstdlib>
#include <limits>

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

namespace graspd::planner {

double WrenchHull::largestOffset() const {
  if (offsets.size() == 0) return std::numeric_limits<double>::infinity();
  return offsets.maxCoeff();
}

double WrenchHull::epsilon() const {
  const double worst = largestOffset();
  return worst < 0.0 ? -worst : 0.0;
}

int WrenchHull::nearestFacet() const {
  if (offsets.size() == 0) return -1;
  Eigen::Index best;
  offsets.maxCoeff(&best);
  return static_cast<int>(best);
}

namespace {

// qhull reports through a FILE*; an in-memory stream keeps its diagnostics out of stderr.
class MemoryStream {
 public:
  MemoryStream() : file_(open_memstream(&buffer_, &size_)) {}
  ~MemoryStream() {
    if (file_) std::fclose(file_);
    std::free(buffer_);
  }
  MemoryStream(const MemoryStream&) = delete;
  MemoryStream& operator=(const MemoryStream&) = delete;
  FILE* file() const { return file_; }
  std::string text() {
    if (file_) std::fflush(file_);
    return buffer_ ? std::string(buffer_, size_) : std::string();
  }

 private:
  char* buffer_ = nullptr;
  size_t size_ = 0;
  FILE* file_;
};

}  // namespace

WrenchHull computeWrenchHull(const Matrix6X& w) {
  WrenchHull hull;
  const int n = static_cast<int>(w.cols());
  if (n < 7) {
    hull.qhull_message = "fewer than 7 points cannot span a 6-D hull";
    return hull;
  }
  std::vector<coordT> points(w.data(), w.data() + 6 * static_cast<std::size_t>(n));
  MemoryStream errors;
  qhT qh_storage;
  qhT* qh = &qh_storage;
  qh_zero(qh, errors.file());
  char options[] = "qhull Qt";
  const int exitcode =
      qh_new_qhull(qh, 6, n, points.data(), False, options, nullptr, errors.file());
  if (exitcode == 0) {
    hull.full_dimensional = true;
    int count = 0;
    facetT* facet;
    FORALLfacets {
      ++count;
    }
    hull.normals.resize(6, count);
    hull.offsets.resize(count);
    hull.facet_vertices.resize(count);
    int f = 0;
    FORALLfacets {
      for (int d = 0; d < 6; ++d) hull.normals(d, f) = facet->normal[d];
      hull.offsets[f] = facet->offset;
      vertexT *vertex, **vertexp;
      FOREACHvertex_(facet->vertices) {
        hull.facet_vertices[f].push_back(qh_pointid(qh, vertex->point));
      }
      ++f;
    }
    qh_getarea(qh, qh->facet_list);
    hull.volume = qh->totvol;
  } else {
    hull.qhull_message = errors.text();
    // Keep the first line: qhull's messages run to many lines of advice.
    const auto eol = hull.qhull_message.find('\n');
    if (eol != std::string::npos) hull.qhull_message.resize(eol);
  }
  qh_freeqhull(qh, !qh_ALL);
  int curlong, totlong;
  qh_memfreeshort(qh, &curlong, &totlong);
  return hull;
}

double ferrariCannyEpsilon(const Matrix6X& w) {
  if (w.cols() <= SimplicialHull::kMaxPoints) {
    // One workspace per thread: its facet buffers (thousands of facets) are then allocated and
    // paged in once, not on every call. Per-thread, so no lock and no shared state.
    thread_local SimplicialHull hull;
    return hull.compute(w) ? hull.epsilon() : 0.0;
  }
  return computeWrenchHull(w).epsilon();
}

}  // namespace graspd::planner
