// `graspctl analyze`: one JSON grasp description in, one JSON analysis out.
// The document format is specified in docs/graspctl-analyze.md.
#pragma once

#include <iosfwd>

#include "config/json_fields.hpp"
#include "planner/grasp_analysis.hpp"

namespace graspd::graspctl {

using config::Json;

// Parses and validates a request document (throws planner::InvalidInput naming the field).
planner::GraspAnalysisRequest parseAnalyzeRequest(const Json& document);
struct AnalyzeOutputOptions {
  bool include_wrenches = true;  // "primitive_wrenches" (N × 6 numbers)
};

// The output document for an analysis.
Json analysisToJson(const planner::GraspAnalysisRequest& request,
                    const planner::GraspAnalysis& analysis,
                    const AnalyzeOutputOptions& options = {});

// Reads a document from `in`, writes the analysis to `out`, or one line to `err`.
// Returns the process exit code: 0 success, 1 bad input.
int runAnalyze(std::istream& in, std::ostream& out, std::ostream& err,
               const AnalyzeOutputOptions& options = {});

}  // namespace graspd::graspctl
