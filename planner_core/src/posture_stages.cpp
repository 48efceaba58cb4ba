// The stages of the posture optimisation; see posture_stages.hpp.
#include "posture_stages.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <random>

#include <nlopt.h>

#include "planner_core/closing_posture.hpp"

namespace graspd::planner {

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// What an SLSQP run minimises: stage 1's d_Q; stage 2's w₁/c + w₂/D′; or, in the first phase
// of stage 2 when the stage-1 posture does not yet keep the deviated contacts, the epigraph
// form max t s.t. t ≤ every margin term (an extra variable t after v).
enum class Objective { QDistance, Compatibility, MarginEpigraph };

using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// SLSQP's first step is the steepest-descent step of an identity Hessian, so the objective's
// scale sets how far it jumps: stage 2's objectives are O(1) at the start, and a full step
// would fling the fingertips centimetres off the surface. Scaled down, the BFGS update learns
// the curvature within a few iterations instead.
constexpr double kStage2Scale = 1e-3;

// Everything an NLopt callback needs; errors are carried out of the C callbacks, not thrown
// through them.
struct StageContext {
  explicit StageContext(PostureProblem& p) : problem(p) {}
  PostureProblem& problem;
  Objective goal = Objective::QDistance;
  bool force_closure = false;  // d_Q ≤ −m_fc applies
  bool margin_bound = false;   // every margin term ≥ m_D applies
  double c_scale = 1.0, d_scale = 1.0;
  int evaluations = 0;
  std::exception_ptr error;
  nlopt_opt opt = nullptr;
  // The margin terms cost a hull per contact direction; objective and constraints share them.
  Eigen::VectorXd cached_x, cached_terms;
  Eigen::MatrixXd cached_jacobian;

  // The best posture seen that meets every constraint of the run: D′ and the task margin jump
  // where the hull's facets change, so SLSQP's last iterate is not always its best feasible one.
  Eigen::VectorXd best_x;
  double best_score = -HUGE_VAL;
  double stop_score = HUGE_VAL;  // stop the run once a feasible point scores this much

  const Eigen::VectorXd* lower = nullptr;
  const Eigen::VectorXd* upper = nullptr;

  int nv() const { return problem.variableCount(); }
  bool epigraph() const { return goal == Objective::MarginEpigraph; }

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

// SLSQP's iterates meet the surface equalities only to its tolerance; a few minimum-norm
// Gauss–Newton steps put the fingertips on the surface to round-off (at the end of a run the
// correction is ~1e-7 rad, so nothing else moves measurably; a correction beyond 1 cm is not a
// polish and is left to the report).
void polishOntoSurface(PostureProblem& problem, Eigen::VectorXd& x, const Eigen::VectorXd& lower,
                       const Eigen::VectorXd& upper) {
  Eigen::VectorXd r;
  Eigen::MatrixXd jac;
  for (int it = 0; it < 20; ++it) {
    problem.surfaceResiduals(x, r, &jac);
    if (r.cwiseAbs().maxCoeff() < 1e-13) return;
    // Variables sitting on a bound do not take part (the clamp would undo their share).
    for (int k = 0; k < x.size(); ++k)
      if (x[k] <= lower[k] || x[k] >= upper[k]) jac.col(k).setZero();
    const Eigen::MatrixXd jjt = jac * jac.transpose();
    const Eigen::VectorXd step = jac.transpose() * jjt.ldlt().solve(r);
    if (!step.allFinite() || step.norm() > 1e-2) return;  // not a polish: leave it to the report
    x = (x - step).cwiseMax(lower).cwiseMin(upper);
  }
}

template <class F>
void guarded(StageContext& ctx, F&& body) {
  try {
    body();
  } catch (...) {
    ctx.error = std::current_exception();
    nlopt_force_stop(ctx.opt);
  }
}

double objective(unsigned n, const double* x, double* grad, void* data) {
  auto& ctx = *static_cast<StageContext*>(data);
  double value = 0.0;
  guarded(ctx, [&] {
    ++ctx.evaluations;
    const Eigen::VectorXd v = Eigen::Map<const Eigen::VectorXd>(x, ctx.nv());
    Eigen::VectorXd g = Eigen::VectorXd::Zero(n);
    if (ctx.goal == Objective::QDistance) {
      Eigen::VectorXd gq;
      value = ctx.problem.qDistance(v, grad ? &gq : nullptr);
      if (grad) g = gq;
    } else if (ctx.epigraph()) {
      value = -kStage2Scale * x[ctx.nv()];
      g[ctx.nv()] = -kStage2Scale;
    } else {
      const auto& s = ctx.problem.settings();
      Eigen::VectorXd gc;
      const double c = ctx.problem.compatibility(v, grad ? &gc : nullptr);
      value = kStage2Scale * s.weight_compatibility * ctx.c_scale / c;
      if (grad) g = -kStage2Scale * s.weight_compatibility * ctx.c_scale / (c * c) * gc;
      if (s.weight_d_prime > 0.0 && !s.task) {
        Eigen::Index worst = 0;
        const double d = ctx.terms(v, grad).minCoeff(&worst);
        const double floor = s.d_prime_margin;
        value += kStage2Scale * s.weight_d_prime * ctx.d_scale / std::max(d, floor);
        if (grad && d > floor)
          g -= kStage2Scale * s.weight_d_prime * ctx.d_scale / (d * d) *
               ctx.cached_jacobian.row(worst).transpose();
      }
    }
    if (grad) Eigen::Map<Eigen::VectorXd>(grad, n) = g;
  });
  return value;
}

void surfaceConstraint(unsigned m, double* result, unsigned n, const double* x, double* grad,
                       void* data) {
  auto& ctx = *static_cast<StageContext*>(data);
  guarded(ctx, [&] {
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

constexpr double kSlack = 1e-7;  // SLSQP's iterates meet their linearisations to ~1e-8

// The RHC and, when asked, force closure at x (fingertips already polished onto the surface).
bool meetsConstraints(PostureProblem& problem, const Eigen::VectorXd& x, bool force_closure) {
  Eigen::VectorXd r;
  problem.surfaceResiduals(x, r, nullptr);
  if (r.cwiseAbs().maxCoeff() > kSlack) return false;
  problem.abductionResiduals(x, r, nullptr);
  if (r.size() && r.maxCoeff() > kSlack) return false;
  problem.penetrationResiduals(x, r, nullptr);
  if (r.size() && r.maxCoeff() > kSlack) return false;
  return !force_closure ||
         problem.qDistance(x, nullptr) <= -problem.settings().force_closure_margin + kSlack;
}

// Records an iterate that, once its fingertips are polished onto the surface, meets every
// constraint of the run and scores better than the best so far (score: the smallest margin term
// in the epigraph phase, c otherwise).
void track(StageContext& ctx, const Eigen::VectorXd& v, const Eigen::VectorXd& r, int rows) {
  if (rows > 0 && r.head(rows).maxCoeff() > 1e-5) return;
  Eigen::VectorXd surface;
  ctx.problem.surfaceResiduals(v, surface, nullptr);
  if (surface.cwiseAbs().maxCoeff() > 1e-4) return;
  Eigen::VectorXd x = v;
  polishOntoSurface(ctx.problem, x, *ctx.lower, *ctx.upper);
  const double c = ctx.problem.compatibility(x, nullptr);
  if (!ctx.epigraph() && c <= ctx.best_score) return;
  if (!meetsConstraints(ctx.problem, x, true)) return;
  const double margin = ctx.problem.deviatedMargin(x, nullptr);
  if (ctx.margin_bound && margin < ctx.problem.settings().d_prime_margin) return;
  const double score = ctx.epigraph() ? margin : c;
  if (score <= ctx.best_score) return;
  ctx.best_score = score;
  ctx.best_x = x;
  if (score >= ctx.stop_score) nlopt_force_stop(ctx.opt);
}

int inequalityCount(const StageContext& ctx) {
  return ctx.problem.abductionCount() + ctx.problem.penetrationCount() +
         (ctx.force_closure ? 1 : 0) +
         (ctx.margin_bound || ctx.epigraph() ? ctx.problem.marginTermCount() : 0);
}

void inequalityConstraint(unsigned m, double* result, unsigned n, const double* x, double* grad,
                          void* data) {
  auto& ctx = *static_cast<StageContext*>(data);
  guarded(ctx, [&] {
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
    if (ctx.force_closure) {
      Eigen::VectorXd g;
      part = Eigen::VectorXd::Constant(
          1, ctx.problem.qDistance(v, grad ? &g : nullptr) + s.force_closure_margin);
      append(part, grad ? Eigen::MatrixXd(g.transpose()) : Eigen::MatrixXd());
    }
    if (ctx.margin_bound || ctx.epigraph()) {
      // m_D − term ≤ 0, or in the epigraph t − term ≤ 0.
      const Eigen::VectorXd& terms = ctx.terms(v, grad);
      const double bound = ctx.epigraph() ? x[nv] : s.d_prime_margin;
      const int first = row;
      append(Eigen::VectorXd::Constant(terms.size(), bound) - terms,
             grad ? Eigen::MatrixXd(-ctx.cached_jacobian) : Eigen::MatrixXd());
      if (grad && ctx.epigraph()) jac.block(first, nv, terms.size(), 1).setOnes();
    }
    Eigen::Map<Eigen::VectorXd>(result, m) = r;
    if (grad) Eigen::Map<RowMajor>(grad, m, n) = jac;
    if (ctx.force_closure)
      track(ctx, v, r, m - (ctx.epigraph() ? ctx.problem.marginTermCount() : 0));
  });
}

std::string statusText(nlopt_result r) {
  switch (r) {
    case NLOPT_SUCCESS:
      return "success";
    case NLOPT_STOPVAL_REACHED:
      return "stopval_reached";
    case NLOPT_FTOL_REACHED:
      return "ftol_reached";
    case NLOPT_XTOL_REACHED:
      return "xtol_reached";
    case NLOPT_MAXEVAL_REACHED:
      return "maxeval_reached";
    case NLOPT_MAXTIME_REACHED:
      return "maxtime_reached";
    case NLOPT_ROUNDOFF_LIMITED:
      return "roundoff_limited";
    case NLOPT_FORCED_STOP:
      return "forced_stop";
    case NLOPT_OUT_OF_MEMORY:
      return "out_of_memory";
    case NLOPT_INVALID_ARGS:
      return "invalid_args";
    default:
      return "failure";
  }
}

PostureProblemSettings withTorqueScale(PostureProblemSettings s, const ObjectShape& shape) {
  if (!s.wrench.torque_scale) s.wrench.torque_scale = shape.boundingRadius();
  return s;
}

}  // namespace

StageRunner::StageRunner(const HandModel& hand, const ObjectShape& shape,
                         const PlannerSettings& settings)
    : settings_(settings),
      problem_(HandPosture(hand), shape, withTorqueScale(settings.problem, shape)) {
  const double reach =
      settings.wrist_reach ? *settings.wrist_reach : shape.boundingRadius() + handReach(hand);
  problem_.bounds(reach, lower_, upper_);
}

void StageRunner::polish(Eigen::VectorXd& x) {
  polishOntoSurface(problem_, x, lower_, upper_);
}

StageResult StageRunner::evaluate(const Eigen::VectorXd& v) {
  StageResult s;
  s.v = v;
  s.constraints = problem_.report(v, lower_, upper_, 1e-7);
  const double tol = settings_.rhc_tolerance;
  s.rhc_satisfied = s.constraints.surface <= tol && s.constraints.abduction <= tol &&
                    s.constraints.penetration <= tol && s.constraints.joint_limits <= 1e-12;
  s.q_distance = s.constraints.q_distance;
  s.force_closed = s.q_distance < 0.0;
  s.compatibility = problem_.compatibility(v, nullptr);
  s.d_prime = s.constraints.d_prime;
  return s;
}

StageResult StageRunner::stage1(const Eigen::VectorXd& start) {
  const auto t0 = Clock::now();
  int evaluations = 0;
  Eigen::VectorXd x = start.cwiseMax(lower_).cwiseMin(upper_);
  const std::string status = slsqp(x, static_cast<int>(Objective::QDistance), false, false,
                                   settings_.stage1_evaluations, HUGE_VAL, evaluations);
  return finish(x, status, evaluations, t0);
}

StageResult StageRunner::stage2(const Eigen::VectorXd& start, std::uint64_t search_seed) {
  const auto t0 = Clock::now();
  int evaluations = 0;
  Eigen::VectorXd x = start.cwiseMax(lower_).cwiseMin(upper_);
  const double target = 2 * problem_.settings().d_prime_margin;
  std::string status;
  if (problem_.deviatedMargin(x, nullptr) < target) {
    status = slsqp(x, static_cast<int>(Objective::MarginEpigraph), true, false,
                   settings_.stage2_evaluations, target, evaluations);
    polish(x);
    if (problem_.deviatedMargin(x, nullptr) < target)
      status = raiseMargin(x, target, search_seed, evaluations);
    // Phase 1 did not reach a posture that keeps the deviated contacts: maximising c under a
    // bound it cannot meet would only wander.
    if (problem_.deviatedMargin(x, nullptr) < problem_.settings().d_prime_margin)
      return finish(x, status, evaluations, t0);
  }
  if (settings_.objective == Stage2Objective::Margin) {
    // Maximise the smallest margin term itself: the epigraph run, with no score to stop at.
    status = slsqp(x, static_cast<int>(Objective::MarginEpigraph), true, false,
                   settings_.stage2_evaluations, HUGE_VAL, evaluations);
  } else {
    status = slsqp(x, static_cast<int>(Objective::Compatibility), true, true,
                   settings_.stage2_evaluations, HUGE_VAL, evaluations);
  }
  return finish(x, status, evaluations, t0);
}

// Where D′ jumps (the hull's facets change as contacts slide) SLSQP's model of it breaks
// down; a (1+1) evolution strategy along the surface constraints' tangent space climbs
// through the jumps: random steps, projected so the fingertips stay on the surface, polished,
// kept when they meet the RHC and force closure and raise the margin. Deterministic (seeded).
std::string StageRunner::raiseMargin(Eigen::VectorXd& x, double target, std::uint64_t search_seed,
                                     int& evaluations) {
  std::mt19937_64 rng(search_seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  const int nv = problem_.variableCount(), w = problem_.posture().wristIndex();
  Eigen::VectorXd scale = Eigen::VectorXd::Ones(nv);
  scale.segment<3>(w).setConstant(0.02);     // m per unit step
  scale.segment<3>(w + 3).setConstant(0.2);  // rad per unit step
  double best = problem_.deviatedMargin(x, nullptr), sigma = 0.05;
  Eigen::VectorXd r;
  Eigen::MatrixXd jac;
  for (int it = 0; it < settings_.margin_search_steps && best < target; ++it) {
    ++evaluations;
    Eigen::VectorXd step(nv);
    for (int k = 0; k < nv; ++k) step[k] = sigma * scale[k] * normal(rng);
    problem_.surfaceResiduals(x, r, &jac);
    step -= jac.transpose() * (jac * jac.transpose()).ldlt().solve(jac * step);
    Eigen::VectorXd y = (x + step).cwiseMax(lower_).cwiseMin(upper_);
    polish(y);
    const double m =
        meetsConstraints(problem_, y, true) ? problem_.deviatedMargin(y, nullptr) : -HUGE_VAL;
    if (m > best) {
      best = m;
      x = y;
      sigma = std::min(1.0, sigma * 1.5);
    } else {
      sigma = std::max(1e-4, sigma * 0.85);
    }
  }
  return best >= target ? "target_reached" : "margin_search_exhausted";
}

StageResult StageRunner::finish(Eigen::VectorXd& x, const std::string& status, int evaluations,
                                Clock::time_point t0) {
  polish(x);
  StageResult s = evaluate(x);
  s.solver_status = status;
  s.evaluations = evaluations;
  s.seconds = secondsSince(t0);
  return s;
}

// One SLSQP run from v; v becomes its best feasible point (or its last iterate when it saw
// none). `stop_score`: in stage 2, a feasible point scoring this ends the run.
std::string StageRunner::slsqp(Eigen::VectorXd& v, int goal_index, bool force_closure,
                               bool margin_bound, int max_evaluations, double stop_score,
                               int& evaluations) {
  const auto goal = static_cast<Objective>(goal_index);
  StageContext ctx(problem_);
  ctx.stop_score = stop_score;
  ctx.lower = &lower_;
  ctx.upper = &upper_;
  ctx.goal = goal;
  ctx.force_closure = force_closure;
  ctx.margin_bound = margin_bound;
  const int nv = problem_.variableCount();
  const int n = nv + (ctx.epigraph() ? 1 : 0);
  Eigen::VectorXd x(n), lo(n), hi(n);
  x.head(nv) = v;
  lo.head(nv) = lower_;
  hi.head(nv) = upper_;
  if (ctx.epigraph()) {
    x[nv] = problem_.deviatedMargin(v, nullptr);
    lo[nv] = -HUGE_VAL;
    hi[nv] = HUGE_VAL;
  }
  if (goal == Objective::Compatibility) {
    ctx.c_scale = problem_.compatibility(v, nullptr);
    // 1/D′ is weighed against the grasp's own quality scale |d_Q|: w₂ = 1 makes a D′ of the
    // size of |d_Q| count as much as the starting c.
    ctx.d_scale = std::abs(problem_.qDistance(v, nullptr));
  }
  nlopt_opt opt = nlopt_create(NLOPT_LD_SLSQP, static_cast<unsigned>(n));
  ctx.opt = opt;
  nlopt_set_lower_bounds(opt, lo.data());
  nlopt_set_upper_bounds(opt, hi.data());
  nlopt_set_min_objective(opt, objective, &ctx);
  const std::vector<double> eq_tol(problem_.surfaceCount(), 1e-10);
  nlopt_add_equality_mconstraint(opt, problem_.surfaceCount(), surfaceConstraint, &ctx,
                                 eq_tol.data());
  const int m = inequalityCount(ctx);
  const std::vector<double> in_tol(m, 1e-10);
  if (m > 0) nlopt_add_inequality_mconstraint(opt, m, inequalityConstraint, &ctx, in_tol.data());
  nlopt_set_xtol_rel(opt, 1e-7);
  nlopt_set_ftol_rel(opt, 1e-9);
  nlopt_set_maxeval(opt, max_evaluations);
  double f = 0.0;
  const nlopt_result status = nlopt_optimize(opt, x.data(), &f);
  nlopt_destroy(opt);
  evaluations += ctx.evaluations;
  if (ctx.error) std::rethrow_exception(ctx.error);
  v = ctx.best_x.size() ? ctx.best_x : Eigen::VectorXd(x.head(nv));
  if (status == NLOPT_FORCED_STOP) return "target_reached";
  return statusText(status);
}

}  // namespace graspd::planner
