// NloptRun: one NLopt optimisation, owning its nlopt_opt (RAII: created in the constructor,
// destroyed with the object, never copied).
//
// NLopt's callbacks are C functions, so an exception must not cross them: a callback runs its
// body through guarded(), which catches whatever it throws, stops the run (nlopt_force_stop)
// and keeps the exception; optimize() rethrows it once NLopt has returned. Internal to
// planner (slsqp_stage.cpp).
#pragma once

#include <exception>
#include <utility>

#include <nlopt.h>
#include <Eigen/Core>

#include "planner/posture_optimizer.hpp"

namespace graspd::planner {

class NloptRun {
 public:
  NloptRun(nlopt_algorithm algorithm, int variables);
  ~NloptRun();
  NloptRun(const NloptRun&) = delete;
  NloptRun& operator=(const NloptRun&) = delete;

  void setBounds(const Eigen::VectorXd& lower, const Eigen::VectorXd& upper);
  void setStopping(double x_tolerance_rel, double f_tolerance_rel, int max_evaluations);
  void setMinObjective(nlopt_func objective, void* data);
  // m rows of equalities h(x) = 0 or inequalities g(x) ≤ 0, each row with `tolerance`.
  void addEqualities(int rows, nlopt_mfunc constraints, void* data, double tolerance);
  void addInequalities(int rows, nlopt_mfunc constraints, void* data, double tolerance);

  // Runs from x (the result replaces it); rethrows an exception a callback raised.
  SolverStatus optimize(Eigen::VectorXd& x);
  void forceStop() noexcept { nlopt_force_stop(opt_); }

  // Runs a callback's body; an exception stops the run and waits for optimize() to rethrow it.
  template <class Body>
  void guarded(Body&& body) noexcept {
    try {
      std::forward<Body>(body)();
    } catch (...) {
      if (!error_) error_ = std::current_exception();
      forceStop();
    }
  }

 private:
  nlopt_opt opt_ = nullptr;
  std::exception_ptr error_;
};

SolverStatus solverStatusOf(nlopt_result result);

}  // namespace graspd::planner
