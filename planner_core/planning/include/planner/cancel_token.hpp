// CancelToken: how a caller stops a running planGrasp (graspd's worker, for an aborted or
// superseded goal, and at shutdown). Copies share one flag: the caller keeps one, the planner's
// settings carry another. The planner looks at it between objective evaluations (every SLSQP
// callback and margin-search trial) and between rounds and batches, so a cancel takes effect
// within one evaluation on each worker (well under 100 ms for the seed's problems), and the
// plan comes back infeasible with `cancelled` set. A default token has no flag and is never
// cancelled (no allocation). Thread-safe: cancel() from any thread, cancelled() lock-free.
#pragma once

#include <atomic>
#include <memory>

namespace graspd::planner {

class CancelToken {
 public:
  CancelToken() = default;  // never cancelled
  // A token that cancel() can set.
  static CancelToken make() {
    CancelToken t;
    t.flag_ = std::make_shared<std::atomic<bool>>(false);
    return t;
  }
  void cancel() const noexcept {
    if (flag_) flag_->store(true, std::memory_order_release);
  }
  bool cancelled() const noexcept { return flag_ && flag_->load(std::memory_order_acquire); }

 private:
  std::shared_ptr<std::atomic<bool>> flag_;
};

}  // namespace graspd::planner
