// The SLSQP runs of the posture optimisation; see slsqp_stage.hpp.
#include "slsqp_stage.hpp"

#include <algorithm>
#include <cmath>

#include "nlopt_run.hpp"
#include "surface_polish.hpp"

namespace graspd::planner {

namespace {

using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// Everything the callbacks of one run share.
struct RunContext {
  RunContext(PostureProblem& p, const PostureSolverSettings& s, const SlsqpStage& st,
             const Eigen::VectorXd& lo, const Eigen::VectorXd& hi)
      : problem(p), settings(s), stage(st), lower(lo), upper(hi) {}
  PostureProblem& problem;
  const PostureSolverSettings& settings;
  const SlsqpStage& stage;
  const Eigen::VectorXd& lower;
  const Eigen::VectorXd& upper;
  NloptRun* run = nullptr;
  double c_scale = 1.0, d_scale = 1.0;
  int evaluations = 0;
  // The margin terms cost a hull per contact direction; objective and constraints share them.
  Eigen::VectorXd cached_x, cached_terms;
  Eigen::MatrixXd cached_jacobian;
  // The best iterate seen that meets every constraint of the run.
  Eigen::VectorXd best_x;
  double best_score = -HUGE_VAL;

  int nv() const { return problem.variableCount(); }
  bool epigraph() const { return stage.goal == SlsqpObjective::MarginEpigraph; }
  double scale() const { return settings.slsqp.stage2_objective_scale; }

  const Eigen::VectorXd& terms(const Eigen::VectorXd& v, bool with_jacobian) {
    const bool hit = cached_x.size() == v.size() && cached_x == v &&
                     (!with_jacobian || cached_jacobian.size() > 0);
    if (!hit) {
      cached_jacobian.resize(0, 0);
      cached_terms = problem.marginTerms(v, with_jacobian ? &cached_jacobian : nullptr);
      cached_x = v;
    }
    return cached_terms;
  }
};

double compatibilityObjective(RunContext& ctx, const Eigen::VectorXd& v, double* grad,
                              Eigen::VectorXd& g) {
  const auto& s = ctx.problem.settings();
  const double k = ctx.scale();
  Eigen::VectorXd gc;
  const double c = ctx.problem.compatibility(v, grad ? &gc : nullptr);
  double value = k * s.weight_compatibility * ctx.c_scale / c;
  if (grad) g = -k * s.weight_compatibility * ctx.c_scale / (c * c) * gc;
  if (s.weight_d_prime > 0.0 && !s.task) {
    Eigen::Index worst = 0;
    const double d = ctx.terms(v, grad).minCoeff(&worst);
    const double floor = s.d_prime_margin;
    value += k * s.weight_d_prime * ctx.d_scale / std::max(d, floor);
    if (grad && d > floor)
      g -=
          k * s.weight_d_prime * ctx.d_scale / (d * d) * ctx.cached_jacobian.row(worst).transpose();
  }
  return value;
}

double objective(unsigned n, const double* x, double* grad, void* data) {
  auto& ctx = *static_cast<RunContext*>(data);
  double value = 0.0;
  if (ctx.stage.cancel != nullptr && ctx.stage.cancel->cancelled()) ctx.run->forceStop();
  ctx.run->guarded([&] {
    ++ctx.evaluations;
    const Eigen::VectorXd v = Eigen::Map<const Eigen::VectorXd>(x, ctx.nv());
    Eigen::VectorXd g = Eigen::VectorXd::Zero(n);
    if (ctx.stage.goal == SlsqpObjective::QDistance) {
      Eigen::VectorXd gq;
      value = ctx.problem.qDistance(v, grad ? &gq : nullptr);
      if (grad) g = gq;
    } else if (ctx.epigraph()) {
      value = -ctx.scale() * x[ctx.nv()];
      g[ctx.nv()] = -ctx.scale();
    } else {
      value = compatibilityObjective(ctx, v, grad, g);
    }
    if (grad) Eigen::Map<Eigen::VectorXd>(grad, n) = g;
  });
  return value;
}

void surfaceConstraint(unsigned m, double* result, unsigned n, const double* x, double* grad,
                       void* data) {
  auto& ctx = *static_cast<RunContext*>(data);
  ctx.run->guarded([&] {
    const Eigen::VectorXd v = Eigen::Map<const Eigen::VectorXd>(x, ctx.nv());
    Eigen::VectorXd r;
    Eigen::MatrixXd jac;
    ctx.problem.surfaceResiduals(v, r, grad ? &jac : nullptr);
    Eigen::Map<Eigen::VectorXd>(result, m) = r;
    if (grad) {
      auto out = Eigen::Map<RowMajor>(grad, m, n);
      out.setZero();
      out.leftCols(ctx.nv()) = jac;
    }
  });
}

// Records an iterate that, once its fingertips are polished onto the surface, meets every
// constraint of the run and scores better than the best so far (score: the smallest margin term
// in the epigraph phase, c otherwise).
void offerIterate(RunContext& ctx, const Eigen::VectorXd& v, const Eigen::VectorXd& r, int rows) {
  const IterateAcceptance& accept = ctx.settings.acceptance;
  if (rows > 0 && r.head(rows).maxCoeff() > accept.candidate_inequality_gap) return;
  Eigen::VectorXd surface;
  ctx.problem.surfaceResiduals(v, surface, nullptr);
  if (surface.cwiseAbs().maxCoeff() > accept.candidate_surface_gap) return;
  Eigen::VectorXd x = v;
  polishOntoSurface(ctx.problem, x, ctx.lower, ctx.upper, ctx.settings.polish);
  const double c = ctx.problem.compatibility(x, nullptr);
  if (!ctx.epigraph() && c <= ctx.best_score) return;
  if (!meetsConstraints(ctx.problem, x, true, accept.constraint_slack)) return;
  const double margin = ctx.problem.deviatedMargin(x, nullptr);
  if (ctx.stage.margin_bound && margin < ctx.problem.settings().d_prime_margin) return;
  const double score = ctx.epigraph() ? margin : c;
  if (score <= ctx.best_score) return;
  ctx.best_score = score;
  ctx.best_x = x;
  if (score >= ctx.stage.stop_score) ctx.run->forceStop();
}

int inequalityCount(const RunContext& ctx) {
  return ctx.problem.abductionCount() + ctx.problem.penetrationCount() +
         (ctx.stage.force_closure ? 1 : 0) +
         (ctx.stage.margin_bound || ctx.epigraph() ? ctx.problem.marginTermCount() : 0);
}

// Rows: abduction order, clearance, then d_Q + m_fc ≤ 0, then m_D − term ≤ 0 (or in the
// epigraph t − term ≤ 0).
void inequalityConstraint(unsigned m, double* result, unsigned n, const double* x, double* grad,
                          void* data) {
  auto& ctx = *static_cast<RunContext*>(data);
  ctx.run->guarded([&] {
    const int nv = ctx.nv();
    const Eigen::VectorXd v = Eigen::Map<const Eigen::VectorXd>(x, nv);
    Eigen::VectorXd r(m), part;
    Eigen::MatrixXd jac = Eigen::MatrixXd::Zero(m, n), part_jac;
    int row = 0;
    auto append = [&](const Eigen::VectorXd& values, const Eigen::MatrixXd& rows) {
      r.segment(row, values.size()) = values;
      if (grad) jac.block(row, 0, values.size(), nv) = rows;
      row += static_cast<int>(values.size());
    };
    ctx.problem.abductionResiduals(v, part, grad ? &part_jac : nullptr);
    append(part, part_jac);
    ctx.problem.penetrationResiduals(v, part, grad ? &part_jac : nullptr);
    append(part, part_jac);
    const auto& s = ctx.problem.settings();
    if (ctx.stage.force_closure) {
      Eigen::VectorXd g;
      part = Eigen::VectorXd::Constant(
          1, ctx.problem.qDistance(v, grad ? &g : nullptr) + s.force_closure_margin);
      append(part, grad ? Eigen::MatrixXd(g.transpose()) : Eigen::MatrixXd());
    }
    if (ctx.stage.margin_bound || ctx.epigraph()) {
      const Eigen::VectorXd& terms = ctx.terms(v, grad);
      const double bound = ctx.epigraph() ? x[nv] : s.d_prime_margin;
      const int first = row;
      append(Eigen::VectorXd::Constant(terms.size(), bound) - terms,
             grad ? Eigen::MatrixXd(-ctx.cached_jacobian) : Eigen::MatrixXd());
      if (grad && ctx.epigraph()) jac.block(first, nv, terms.size(), 1).setOnes();
    }
    Eigen::Map<Eigen::VectorXd>(result, m) = r;
    if (grad) Eigen::Map<RowMajor>(grad, m, n) = jac;
    if (ctx.stage.force_closure)
      offerIterate(ctx, v, r, m - (ctx.epigraph() ? ctx.problem.marginTermCount() : 0));
  });
}

}  // namespace

SolverStatus runSlsqp(PostureProblem& problem, const PostureSolverSettings& settings,
                      const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                      const SlsqpStage& stage, Eigen::VectorXd& v, int& evaluations) {
  RunContext ctx(problem, settings, stage, lower, upper);
  const int nv = problem.variableCount();
  const int n = nv + (ctx.epigraph() ? 1 : 0);
  Eigen::VectorXd x(n), lo(n), hi(n);
  x.head(nv) = v;
  lo.head(nv) = lower;
  hi.head(nv) = upper;
  if (ctx.epigraph()) {
    x[nv] = problem.deviatedMargin(v, nullptr);
    lo[nv] = -HUGE_VAL;
    hi[nv] = HUGE_VAL;
  }
  if (stage.goal == SlsqpObjective::Compatibility) {
    ctx.c_scale = problem.compatibility(v, nullptr);
    // 1/D′ is weighed against the grasp's own quality scale |d_Q|: w₂ = 1 makes a D′ of the
    // size of |d_Q| count as much as the starting c.
    ctx.d_scale = std::abs(problem.qDistance(v, nullptr));
  }
  const SlsqpSettings& slsqp = settings.slsqp;
  NloptRun run(NLOPT_LD_SLSQP, n);
  ctx.run = &run;
  run.setBounds(lo, hi);
  run.setMinObjective(objective, &ctx);
  run.addEqualities(problem.surfaceCount(), surfaceConstraint, &ctx, slsqp.equality_tolerance);
  run.addInequalities(inequalityCount(ctx), inequalityConstraint, &ctx, slsqp.inequality_tolerance);
  run.setStopping(slsqp.x_tolerance_rel, slsqp.f_tolerance_rel, stage.max_evaluations);
  const SolverStatus status = run.optimize(x);
  evaluations += ctx.evaluations;
  v = ctx.best_x.size() ? ctx.best_x : Eigen::VectorXd(x.head(nv));
  return status == SolverStatus::ForcedStop ? SolverStatus::TargetReached : status;
}

}  // namespace graspd::planner
