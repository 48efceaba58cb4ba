// Build probe (tests/build/CMakeLists.txt): code that links only graspd::planner_online must
// not reach the offline planner. Including a planner header here has to fail to compile; the
// build test expects exactly that failure.
#include "planner/posture_optimizer.hpp"

int main() {
  return 0;
}
