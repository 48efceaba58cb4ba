# planner_core: the mathematics of graspd, in two libraries split by what may run where.
#
#   online/   → graspd::planner_online  Eigen only. What the control loop and the force worker
#                                        link: contacts, cones, hand kinematics, the flexible-joint
#                                        law, tactile geometry, contact stop, the robust force LP.
#   planning/ → graspd::planner         + qhull, GLPK, NLopt. The offline planner: hulls,
#                                        Q-distance, ICRs, D′, the posture optimiser, robustness.
#
# The dependency runs one way (planner → planner_online), and each library has its own include
# root, so code that links only planner_online cannot include a planner header: the build test
# tests/build/ proves it.
add_subdirectory(online)
add_subdirectory(planning)
