// Reference Q-distance through the general LP backend (GLPK): the same LPs as QDistanceSolver
// (eqs. 3.1 and 3.8) written as general LPs and solved by a different solver. It is the oracle
// of the dense solver in tests and its baseline in bench/. Values only, no derivatives.
// Units: those of W.
#pragma once

#include "planner/online_types.hpp"
#include "planner_online/wrench_types.hpp"

namespace graspd::planner {

// d_Q⁺(p, co(W)) for Q = co(columns of q); +inf if the LP fails.
double referenceQDistancePlus(const Matrix6X& w, const Matrix6X& q, const Vector6& p);
// d_Q⁻(p, co(W)); +inf if p ∉ co(W) or an LP fails.
double referenceQDistanceMinus(const Matrix6X& w, const Matrix6X& q, const Vector6& p);

}  // namespace graspd::planner
