// The RAII NLopt run; see nlopt_run.hpp.
#include "nlopt_run.hpp"

#include <new>
#include <vector>

namespace graspd::planner {

NloptRun::NloptRun(nlopt_algorithm algorithm, int variables)
    : opt_(nlopt_create(algorithm, static_cast<unsigned>(variables))) {
  if (!opt_) throw std::bad_alloc();
}

NloptRun::~NloptRun() {
  nlopt_destroy(opt_);
}

void NloptRun::setBounds(const Eigen::VectorXd& lower, const Eigen::VectorXd& upper) {
  nlopt_set_lower_bounds(opt_, lower.data());
  nlopt_set_upper_bounds(opt_, upper.data());
}

void NloptRun::setStopping(double x_tolerance_rel, double f_tolerance_rel, int max_evaluations) {
  nlopt_set_xtol_rel(opt_, x_tolerance_rel);
  nlopt_set_ftol_rel(opt_, f_tolerance_rel);
  nlopt_set_maxeval(opt_, max_evaluations);
}

void NloptRun::setMinObjective(nlopt_func objective, void* data) {
  nlopt_set_min_objective(opt_, objective, data);
}

void NloptRun::addEqualities(int rows, nlopt_mfunc constraints, void* data, double tolerance) {
  const std::vector<double> tol(static_cast<std::size_t>(rows), tolerance);  // NLopt copies it
  nlopt_add_equality_mconstraint(opt_, static_cast<unsigned>(rows), constraints, data, tol.data());
}

void NloptRun::addInequalities(int rows, nlopt_mfunc constraints, void* data, double tolerance) {
  if (rows == 0) return;
  const std::vector<double> tol(static_cast<std::size_t>(rows), tolerance);
  nlopt_add_inequality_mconstraint(opt_, static_cast<unsigned>(rows), constraints, data,
                                   tol.data());
}

SolverStatus NloptRun::optimize(Eigen::VectorXd& x) {
  double f = 0.0;
  const nlopt_result result = nlopt_optimize(opt_, x.data(), &f);
  if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
  return solverStatusOf(result);
}

SolverStatus solverStatusOf(nlopt_result result) {
  switch (result) {
    case NLOPT_SUCCESS:
      return SolverStatus::Success;
    case NLOPT_STOPVAL_REACHED:
      return SolverStatus::StopValueReached;
    case NLOPT_FTOL_REACHED:
      return SolverStatus::FtolReached;
    case NLOPT_XTOL_REACHED:
      return SolverStatus::XtolReached;
    case NLOPT_MAXEVAL_REACHED:
      return SolverStatus::MaxEvaluationsReached;
    case NLOPT_MAXTIME_REACHED:
      return SolverStatus::MaxTimeReached;
    case NLOPT_ROUNDOFF_LIMITED:
      return SolverStatus::RoundoffLimited;
    case NLOPT_FORCED_STOP:
      return SolverStatus::ForcedStop;
    case NLOPT_OUT_OF_MEMORY:
      return SolverStatus::OutOfMemory;
    case NLOPT_INVALID_ARGS:
      return SolverStatus::InvalidArguments;
    default:
      return SolverStatus::Failure;
  }
}

}  // namespace graspd::planner
