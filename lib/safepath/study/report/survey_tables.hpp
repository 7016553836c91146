#pragma once
// The online survey study's tables (survey_summary.hpp): where each strategy
// stops, the goal over fields, the paired comparisons and the risk-aware plans.
#include <string>
#include <vector>

#include "safepath/study/analysis/survey_summary.hpp"

namespace safepath::study {

// Writes <tables>/survey_study.md and survey_fields.csv, and <out>/survey_curves.csv,
// survey_saved.csv and survey_calibration.csv (the figures' data), from <out>/survey_study.csv; and
// <tables>/survey_study_cost.md (its computing time) from survey_study_timing.csv.
void write_survey_tables(const std::string& out_dir, const std::string& tables_dir, const SurveySummaryOptions& options);

}  // namespace safepath::study
