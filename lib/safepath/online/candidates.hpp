#pragma once
// The legs a greedy strategy chooses from, and what a leg would observe
// (docs/design.md §4.11). Candidates: centres on a lattice, 16 headings (both
// directions of 8 lines), three lengths, every one wholly inside the field.
// A leg's gain is the sum of an acquisition map over the distinct bins its
// swath would reach; strategies pick the best gain per metre flown.
#include <optional>
#include <vector>

#include "safepath/field/field.hpp"
#include "safepath/survey/online_survey.hpp"

namespace safepath::online {

struct CandidateOptions {
  double centre_spacing_m = 16.0;
  std::vector<double> lengths_m{40.0, 80.0, 160.0};  // the shortest is the minimum leg length
  int headings = 16;
};

std::vector<survey::Leg> candidate_legs(const field::Field& extent, const CandidateOptions& options = {});

// Values on the survey's bins (bin_size_m squares from the field's lower-left corner).
class BinMap {
 public:
  BinMap(const field::Field& extent, double bin_size_m);
  int cols() const { return cols_; }
  int rows() const { return rows_; }
  int size() const { return cols_ * rows_; }
  double bin_size() const { return size_; }
  // Bin centres (size() x 2, row-major, south to north), partial bins centred on their part inside.
  Eigen::MatrixXd centres() const;
  int bin_of(double x, double y) const;  // -1 outside
  std::vector<double>& values() { return values_; }
  const std::vector<double>& values() const { return values_; }

 private:
  double x0_, y0_, size_, x1_, y1_;
  int cols_, rows_;
  std::vector<double> values_;
};

// The distinct bins the sonar swath of `leg` reaches (survey.hpp's ranges;
// points every half a bin along and across track).
std::vector<int> swath_bins(const BinMap& map, const survey::Leg& leg, const survey::SurveyConfig& config);

// The candidates of a field with the bins each one's swath reaches (fixed for the field, so computed once).
struct CandidateSet {
  CandidateSet(const field::Field& extent, const survey::SurveyConfig& config, const CandidateOptions& options = {});
  BinMap map;  // zeros, on the survey's bins: a strategy fills a copy
  std::vector<survey::Leg> legs;
  std::vector<std::vector<int>> swaths;

  // The candidate with the largest gain of `values` (on map's bins) per metre
  // flown (transit from `position` plus the leg), or none if none gains anything.
  std::optional<survey::Leg> best_gain_per_metre(const std::vector<double>& values, const field::Point& position) const;
};

}  // namespace safepath::online
