// Reads a stored reference plan; see reference_plan.hpp.
#include "support/reference_plan.hpp"

#include "config/document_file.hpp"
#include "config/plan_file.hpp"

namespace graspd::testing {

std::shared_ptr<const config::PlannedGrasp> readReferencePlan(const std::string& scenario, const config::PlanRequest& request) {
  const config::Json doc = config::readDocumentFile(std::string(GRASPD_SOURCE_DIR) + "/tests/planner/reference_plans/" +
                                                    scenario + ".plan.json");
  return std::make_shared<config::PlannedGrasp>(config::plannedGraspFromFile(doc, request));
}

}  // namespace graspd::testing
