// The bad-input catalogue (docs/design.md §5, issue 9): every malformed or impossible
// input a researcher can hand the suite, one row each, driven through the real
// binaries. Each row states the exit status (2 = bad input, 1 = a valid
// problem without a solution) and the words the one error line must contain:
// the file or flag, and the field in it. Bad input must also leave no output
// file behind (nothing half-done appears under a final name).
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "support/temp_dir.hpp"

namespace safepath::testing {
namespace {

namespace fs = std::filesystem;

struct Case {
  const char* name;
  const char* tool;
  std::string args;                   // {d} = the case's scratch folder
  int exit_code;                      // 2 bad input, 1 no solution
  std::vector<std::string> mentions;  // in the error line ({d} expanded)
  bool outputs_allowed = false;       // units of work may be kept (resume)
};

std::string expand(std::string text, const std::string& dir) {
  for (std::size_t at; (at = text.find("{d}")) != std::string::npos;) text.replace(at, 3, dir);
  return text;
}

std::string grid(int n, const std::string& rows_text) {
  return "ncols " + std::to_string(n) + "\nnrows " + std::to_string(n) +
         "\nxllcorner 0\nyllcorner 0\ncellsize 1\n" + rows_text;
}

// A 40 m square field of low complexity, optionally with a square obstacle in
// the middle or a wall from south to north.
std::string field40(const std::string& kind) {
  std::ostringstream rows;
  for (int r = 39; r >= 0; --r) {
    for (int c = 0; c < 40; ++c) {
      const bool block = kind == "block" && r >= 15 && r < 25 && c >= 15 && c < 25;
      const bool wall = kind == "wall" && c == 20;
      rows << (c ? " " : "") << (block || wall ? "1" : "0.1");
    }
    rows << '\n';
  }
  return grid(40, rows.str());
}

void write_fixtures(const TempDir& d) {
  d.write("ok.asc", field40("ok"));
  d.write("ok.json", R"({"scenarios": {}})");  // a manifest without realisation hashes
  d.write("block.asc", field40("block"));
  d.write("wall.asc", field40("wall"));
  d.write("small.asc", grid(2, "0 0\n0 0\n"));
  d.write("trunc.asc", grid(3, "0 0.5 1\n0.5 0.5\n"));
  d.write("text.asc", grid(2, "0 abc\n0 0\n"));
  d.write("nan.asc", grid(2, "0 0\nnan 0\n"));
  d.write("range.asc", grid(2, "0 0\n0 1.5\n"));
  d.write("negative.asc", grid(2, "0 -0.25\n0 0\n"));
  d.write("toomany.asc", grid(2, "0 0\n0 0\n0\n"));
  d.write("badkey.asc", "ncolz 2\nnrows 2\ncellsize 1\n0 0\n0 0\n");
  d.write("nonrows.asc", "ncols 2\ncellsize 1\n0 0\n0 0\n");
  d.write("fraction.asc", "ncols 2.5\nnrows 2\ncellsize 1\n0 0\n0 0\n");
  d.write("huge.asc", "ncols 100000\nnrows 100000\ncellsize 1\n0 0 0 0\n");
  d.write("negcell.asc", "ncols 2\nnrows 2\ncellsize -1\n0 0\n0 0\n");
  d.write("nancorner.asc", "ncols 2\nnrows 2\nxllcorner nan\ncellsize 1\n0 0\n0 0\n");
  d.write("nodata.asc", "ncols 2\nnrows 2\ncellsize 1\nNODATA_value -9999\n0 -9999\n0 0\n");
  d.write("empty.asc", "");
  d.write("field.txt", field40("ok"));
  d.write("regular", "a regular file, not a folder\n");
  // A path study's data folder whose one run has a status no planner gives.
  d.write("paths.csv",
          "scenario,planner,alpha,seed,phase,length_m,complexity_gp,complexity_truth,cost,mean_c,max_c,status\n"
          "a,astar,0,1,planned,1,1,1,1,1,1,exploded\na,astar,0,1,executed,1,1,1,1,1,1,reached\n");
  d.write("paths_timing.csv", "scenario,planner,alpha,seed,plan_s,follow_s\na,astar,0,1,0.1,0.1\n");

  d.write("s_malformed.json", R"({"grid": "ok.asc", "start": {"x": 5, "y": 5)");
  d.write("s_array.json", R"([1, 2, 3])");
  d.write("s_nogrid.json", R"({"id": "x"})");
  d.write("s_gridmissing.json", R"({"grid": "nope.asc"})");
  d.write("s_badgrid.json", R"({"grid": "range.asc"})");
  d.write("s_outside.json", R"({"grid": "ok.asc", "start": {"x": 500, "y": 5}})");
  d.write("s_goaloutside.json", R"({"grid": "ok.asc", "goal": {"x": 5, "y": -1}})");
  d.write("s_types.json", R"({"grid": "ok.asc", "start": {"x": "5", "y": 5}})");
  d.write("s_heading.json", R"({"grid": "ok.asc", "start": {"x": 5, "y": 5, "heading_deg": 1e308}})");
  d.write("s_overflow.json", R"({"grid": "ok.asc", "goal": {"x": 5, "y": 1e400}})");
  d.write("s_settings.json", R"({"grid": "ok.asc", "settings": [1]})");

  d.write("train_good.csv", "x,y,value\n1,2,0.5\n3,4,0.25\n5,1,0.75\n");
  d.write("train_ragged.csv", "x,y,value\n1,2,0.5\n3,4\n");
  d.write("train_nan.csv", "x,y,value\n1,2,nan\n");
  d.write("train_text.csv", "x,y,value\n1,2,0.5\nabc,4,0.5\n");
  d.write("train_wide.csv", "x,y,value,extra\n1,2,0.5,1\n");
  d.write("train_empty.csv", "");
  d.write("train_huge.csv", "x,y,value\n1,2,1e200\n3,4,-1e200\n5,1,2e200\n");  // finite values whose squares overflow
  d.write("query_bad.csv", "x,y\n1,oops\n");

  d.write("path_good.csv", "x_m,y_m\n5,5\n35,35\n");
  d.write("path_noy.csv", "x_m,z\n5,5\n35,35\n");
  d.write("path_one.csv", "x_m,y_m\n5,5\n");
  d.write("path_same.csv", "x_m,y_m\n5,5\n5,5\n");
  d.write("path_text.csv", "x_m,y_m\n5,5\nfive,35\n");
  d.write("path_inf.csv", "x_m,y_m\n5,5\ninf,35\n");
  d.write("path_empty.csv", "");

  // Real-field recipes (docs/design.md §4.1) over the .npz fixtures of
  // tests/data/npz, and a truncated copy of one.
  const std::string npz = std::string(SAFEPATH_SOURCE_DIR) + "/tests/data/npz/";
  for (const char* name : {"stored.npz", "fortran.npz", "unsupported.npz"}) d.write(name, slurp(npz + name));
  const std::string stored = slurp(npz + "stored.npz");
  d.write("trunc.npz", stored.substr(0, stored.size() / 2));
  auto recipe = [&](const std::string& name, const std::string& file, const std::string& array,
                    const std::string& kind = "npz", const std::string& crop = "\"rows\": 2, \"cols\": 2",
                    const std::string& extra = "") {
    d.write(name, R"({"id": "r", "grid": "r.asc", "source": {"kind": ")" + kind +
                      R"(", "package": "p", "file": ")" + file + R"(", "array": ")" + array +
                      R"(", "first_row": "south", "first_col": "west", "cell": {"metres": [1, 1]},
                      "crop": {"row": 0, "col": 0, )" + crop +
                      R"(}, "normalisation": {"rule": "quantile", "q": 0.95})" + extra + "}}");
  };
  recipe("r_trunc.json", "trunc.npz", "f4");
  recipe("r_noarray.json", "stored.npz", "topo");
  recipe("r_dtype.json", "unsupported.npz", "complex");
  recipe("r_fortran.json", "fortran.npz", "a");
  recipe("r_1d.json", "stored.npz", "f8");
  recipe("r_kind.json", "stored.npz", "f4", "zip");
  recipe("r_crop.json", "stored.npz", "f4", "npz", "\"rows\": 2, \"cols\": 5");
  recipe("r_nocrop.json", "stored.npz", "f4", "npz", "\"rows\": 2");
  recipe("r_window.json", "stored.npz", "f4", "npz", "\"rows\": 2, \"cols\": 2", ", \"vrm_window\": 2");
  d.write("r_rname.json", R"({"grid": "r.asc", "source": {"kind": "r_dataset", "package": "r-base-core",
          "dataset": "volcano; rm -rf x", "first_row": "south", "first_col": "east", "cell": {"metres": [10, 10]},
          "crop": {"row": 0, "col": 0, "rows": 2, "cols": 2}, "normalisation": {"rule": "quantile", "q": 0.95}}})");
  d.write("r_nosource.json", R"({"grid": "r.asc"})");
}

const std::string kPlan = "--out {d}/out/p.csv ";
const std::string kStudy = "--out {d}/out --tables {d}/out/tables --jobs 1 ";
const std::string kKernelSmall = "--kernels se --turns 1 " + kStudy;
const std::string kReal = "--real --out {d}/out --real-sources ";

const std::vector<Case> kCatalogue = {
    // .asc grids (through the planner, the survey and the studies)
    {"asc_truncated", "plan", kPlan + "--field {d}/trunc.asc", 2, {"{d}/trunc.asc", "data", "truncated"}},
    {"asc_non_numeric", "plan", kPlan + "--field {d}/text.asc", 2, {"{d}/text.asc", "data row 1 column 2", "abc"}},
    {"asc_nan", "plan", kPlan + "--field {d}/nan.asc", 2, {"{d}/nan.asc", "data row 2 column 1", "NaN"}},
    {"asc_above_one", "plan", kPlan + "--field {d}/range.asc", 2, {"{d}/range.asc", "data row 2 column 2", "[0,1]"}},
    {"asc_negative", "survey", "--out {d}/out --scenarios {d}/negative.asc", 2, {"{d}/negative.asc", "data row 1 column 2", "[0,1]"}},
    {"asc_too_many_values", "plan", kPlan + "--field {d}/toomany.asc", 2, {"{d}/toomany.asc", "data", "found more"}},
    {"asc_unknown_header_key", "plan", kPlan + "--field {d}/badkey.asc", 2, {"{d}/badkey.asc", "header 'ncolz'"}},
    {"asc_missing_header_key", "plan", kPlan + "--field {d}/nonrows.asc", 2, {"{d}/nonrows.asc", "header 'nrows'"}},
    {"asc_fractional_size", "plan", kPlan + "--field {d}/fraction.asc", 2, {"{d}/fraction.asc", "ncols", "whole numbers"}},
    {"asc_header_larger_than_file", "plan", kPlan + "--field {d}/huge.asc", 2, {"{d}/huge.asc", "data", "too short"}},
    {"asc_negative_cellsize", "plan", kPlan + "--field {d}/negcell.asc", 2, {"{d}/negcell.asc", "header 'cellsize'"}},
    {"asc_nan_corner", "plan", kPlan + "--field {d}/nancorner.asc", 2, {"{d}/nancorner.asc", "header 'xllcorner'", "finite"}},
    {"asc_nodata_cell", "plan", kPlan + "--field {d}/nodata.asc", 2, {"{d}/nodata.asc", "data row 1 column 2", "NODATA"}},
    {"asc_empty", "plan", kPlan + "--field {d}/empty.asc", 2, {"{d}/empty.asc", "header 'ncols'"}},
    {"asc_missing_file", "plan", kPlan + "--field {d}/nope.asc", 2, {"{d}/nope.asc", "file"}},
    {"asc_truth_other_extent", "plan", kPlan + "--field {d}/ok.asc --truth {d}/small.asc", 2, {"--truth", "extent"}},
    {"asc_scenario_for_study", "kernel_rmse", kKernelSmall + "--scenarios {d}/range.asc", 2, {"{d}/range.asc", "[0,1]"}},

    // start, goal and the planning problem
    {"start_outside_field", "plan", kPlan + "--field {d}/ok.asc --start 500,5", 2, {"--start", "inside the field"}},
    {"goal_outside_field", "plan", kPlan + "--field {d}/ok.asc --goal 5,-3", 2, {"--goal", "inside the field"}},
    {"start_in_obstacle", "plan", kPlan + "--field {d}/block.asc --start 20,20 --goal 35,35", 2, {"--start", "obstacle"}},
    {"goal_in_obstacle", "plan", kPlan + "--field {d}/block.asc --start 5,5 --goal 20,20", 2, {"--goal", "obstacle"}},
    {"start_not_numbers", "plan", kPlan + "--field {d}/ok.asc --start 5,abc", 2, {"--start", "5,abc"}},
    {"rrtstar_start_in_obstacle", "plan", kPlan + "--field {d}/block.asc --planner rrtstar --iterations 50 --start 20,20 --goal 35,35", 2, {"--start", "obstacle"}},
    {"no_path_astar", "plan", kPlan + "--field {d}/wall.asc --start 5,5 --goal 35,35", 1, {"no_path", "--start", "--goal"}, true},
    {"no_path_rrtstar", "plan", kPlan + "--field {d}/wall.asc --planner rrtstar --iterations 200 --turning-radius 3 --start 5,5 --goal 35,35", 1, {"budget_exhausted", "--start", "--goal"}, true},
    {"negative_alpha", "plan", kPlan + "--field {d}/ok.asc --alpha -1", 2, {"--alpha", "-1", ">= 0"}},
    {"nan_alpha", "plan", kPlan + "--field {d}/ok.asc --alpha nan", 2, {"--alpha: a number >= 0, found 'nan'"}},
    {"negative_alpha_in_study", "path_study", kStudy + "--scenarios {d}/ok.asc --planners astar --alphas 0,-0.5", 2, {"--alphas", "-0.5", ">= 0"}},
    {"unknown_planner", "plan", kPlan + "--field {d}/ok.asc --planner dijkstra", 2, {"--planner", "dijkstra"}},
    {"unknown_planner_in_study", "path_study", kStudy + "--scenarios {d}/ok.asc --planners astar,prm", 2, {"--planners", "prm"}},
    {"unknown_planner_lists_registered", "plan", kPlan + "--field {d}/ok.asc --planner rrt", 2, {"--planner", "'rrt'", "registered planners: astar, rrtstar, informed_rrtstar"}},
    {"unknown_planner_in_regret_study", "kernel_rmse", kKernelSmall + "--scenarios {d}/ok.asc --regret-planners astar,bitstar", 2, {"--regret-planners", "'bitstar'", "informed_rrtstar"}},
    {"ompl_log_missing_paths_csv", "ompl_log", "--data {d}/nowhere --out {d}/out", 2, {"{d}/nowhere/paths.csv", "file"}},
    {"ompl_log_unknown_status", "ompl_log", "--data {d} --out {d}/out", 2, {"{d}/paths.csv", "row 1 column 'status'", "exploded"}},
    {"threshold_out_of_range", "plan", kPlan + "--field {d}/ok.asc --threshold 2", 2, {"--threshold", "[0, 1]"}},
    {"bad_connectivity", "plan", kPlan + "--field {d}/ok.asc --connectivity 5", 2, {"--connectivity", "'5'", "8, 16"}},

    // kernels and hyperparameters
    {"unknown_kernel_gp_fit", "gp_fit", "--out {d}/out --train {d}/train_good.csv --kernel foo", 2, {"--kernel", "foo"}},
    {"negative_estimation_cap", "kernel_rmse", kStudy + "--scenarios {d}/ok.asc --turns 1 --max-estimation-points -5", 2, {"--max-estimation-points", "-5"}},
    {"unknown_kernel_study", "kernel_rmse", kStudy + "--scenarios {d}/ok.asc --turns 1 --kernels se,foo", 2, {"--kernels", "foo"}},
    {"kernel_expression_unclosed", "kernel_rmse", kStudy + "--scenarios {d}/ok.asc --turns 1 --kernels 'se,sum(scale(matern3),scale(matern5)'", 2, {"--kernels", "at character 34", "')' closing 'sum('"}},
    {"kernel_expression_unknown_leaf", "gp_fit", "--out {d}/out --train {d}/train_good.csv --kernel 'prod(scale(se),matern7)'", 2, {"--kernel", "at character 16", "'matern7'", "one of the known kernels"}},
    {"kernel_expression_too_many_parts", "kernel_rmse", kStudy + "--scenarios {d}/ok.asc --turns 1 --kernels 'sum(se,matern3,matern5)'", 2, {"--kernels", "at character 15", "sum takes 2"}},
    {"kernel_expression_not_a_combination", "gp_fit", "--out {d}/out --train {d}/train_good.csv --kernel 'matern3(se)'", 2, {"--kernel", "'matern3'", "sum, prod or scale"}},
    {"kernel_expression_two_signal_variances", "gp_fit", "--out {d}/out --train {d}/train_good.csv --kernel 'scale(scale(se))'", 2, {"--kernel", "at character 7", "log_sf"}},
    {"kernel_list_empty_item", "kernel_rmse", kStudy + "--scenarios {d}/ok.asc --turns 1 --kernels 'se,,nn'", 2, {"--kernels", "kernel 2", "found nothing"}},
    {"kernel_list_stray_parenthesis", "kernel_rmse", kStudy + "--scenarios {d}/ok.asc --turns 1 --kernels 'se),nn'", 2, {"--kernels", "at character 3", "a '(' before it"}},
    {"unknown_snapshot_kernel", "kernel_rmse", kKernelSmall + "--scenarios {d}/ok.asc --snapshot-kernels foo", 2, {"--snapshot-kernels", "'foo'"}},
    {"unknown_kernel_path_study", "path_study", kStudy + "--scenarios {d}/ok.asc --kernel foo", 2, {"--kernel", "foo"}},
    {"wrong_hyperparameter_count", "gp_fit", "--out {d}/out --train {d}/train_good.csv --kernel se --hyp 1,2", 2, {"--hyp", "3 values", "found 2"}},
    {"hyperparameter_not_a_number", "gp_fit", "--out {d}/out --train {d}/train_good.csv --kernel se --hyp 1,x,2", 2, {"--hyp", "x"}},

    // training, query and path CSVs
    {"train_ragged_row", "gp_fit", "--out {d}/out --train {d}/train_ragged.csv", 2, {"{d}/train_ragged.csv", "line 3", "3 columns"}},
    {"train_nan", "gp_fit", "--out {d}/out --train {d}/train_nan.csv", 2, {"{d}/train_nan.csv", "line 2 column 3", "finite"}},
    {"train_non_numeric", "gp_fit", "--out {d}/out --train {d}/train_text.csv", 2, {"{d}/train_text.csv", "line 3 column 1", "abc"}},
    {"train_too_wide", "gp_fit", "--out {d}/out --train {d}/train_wide.csv", 2, {"{d}/train_wide.csv", "3 columns"}},
    {"train_empty", "gp_fit", "--out {d}/out --train {d}/train_empty.csv", 2, {"{d}/train_empty.csv"}},
    {"train_missing", "gp_fit", "--out {d}/out --train {d}/nope.csv", 2, {"{d}/nope.csv", "file"}},
    {"query_non_numeric", "gp_fit", "--out {d}/out --train {d}/train_good.csv --kernel se --query {d}/query_bad.csv", 2, {"{d}/query_bad.csv", "line 2 column 2", "oops"}},
    {"path_missing_column", "follow", "--out {d}/out/t.csv --path {d}/path_noy.csv", 2, {"{d}/path_noy.csv", "y_m"}},
    {"path_one_waypoint", "follow", "--out {d}/out/t.csv --path {d}/path_one.csv", 2, {"{d}/path_one.csv", "waypoints"}},
    {"path_repeated_waypoint", "follow", "--out {d}/out/t.csv --path {d}/path_same.csv", 2, {"{d}/path_same.csv", "distinct"}},
    {"path_non_numeric", "follow", "--out {d}/out/t.csv --path {d}/path_text.csv", 2, {"{d}/path_text.csv", "line 3 column 1", "five"}},
    {"path_infinite", "follow", "--out {d}/out/t.csv --path {d}/path_inf.csv", 2, {"{d}/path_inf.csv", "finite"}},
    {"path_empty", "follow", "--out {d}/out/t.csv --path {d}/path_empty.csv", 2, {"{d}/path_empty.csv", "x_m"}},
    {"path_missing", "follow", "--out {d}/out/t.csv --path {d}/nope.csv", 2, {"{d}/nope.csv", "file"}},

    // scenario names and scenario files
    {"scenario_missing_json", "survey", "--out {d}/out --scenarios {d}/nope.json", 2, {"{d}/nope.json", "file"}},
    {"scenario_missing_json_study", "kernel_rmse", kKernelSmall + "--scenarios a,{d}/nope.json", 2, {"{d}/nope.json", "file"}},
    {"list_units_with_shard", "kernel_rmse", kKernelSmall + "--list-units --shard 0/2", 2, {"--list-units", "alone"}},
    {"merge_with_shard", "path_study", kStudy + "--scenarios {d}/ok.asc --merge --shard 0/2", 2, {"--merge", "with --shard"}},
    {"bad_shard_text", "path_study", kStudy + "--scenarios {d}/ok.asc --shard 2/2", 2, {"--shard", "0 <= i < N", "'2/2'"}},
    {"scenario_dir_without_ids", "path_study", kStudy + "--scenarios b --scenario-dir {d}/none", 2, {"{d}/none/b.json", "file"}},
    {"scenario_malformed_json", "survey", "--out {d}/out --scenarios {d}/s_malformed.json", 2, {"{d}/s_malformed.json", "JSON"}},
    {"scenario_not_an_object", "survey", "--out {d}/out --scenarios {d}/s_array.json", 2, {"{d}/s_array.json", "top level"}},
    {"scenario_without_grid", "survey", "--out {d}/out --scenarios {d}/s_nogrid.json", 2, {"{d}/s_nogrid.json", "grid"}},
    {"scenario_grid_missing", "survey", "--out {d}/out --scenarios {d}/s_gridmissing.json", 2, {"{d}/s_gridmissing.json", "grid", "nope.asc"}},
    {"scenario_grid_out_of_range", "survey", "--out {d}/out --scenarios {d}/s_badgrid.json", 2, {"{d}/s_badgrid.json", "grid", "range.asc", "[0,1]"}},
    {"scenario_start_outside", "survey", "--out {d}/out --scenarios {d}/s_outside.json", 2, {"{d}/s_outside.json", "start", "inside the field"}},
    {"scenario_goal_outside", "path_study", kStudy + "--scenarios {d}/s_goaloutside.json", 2, {"{d}/s_goaloutside.json", "goal", "inside the field"}},
    {"scenario_wrong_type", "survey", "--out {d}/out --scenarios {d}/s_types.json", 2, {"{d}/s_types.json", "start.x", "a number"}},
    {"scenario_infinite_heading", "survey", "--out {d}/out --scenarios {d}/s_heading.json", 2, {"{d}/s_heading.json", "start.heading_deg", "finite"}},
    {"scenario_number_overflow", "survey", "--out {d}/out --scenarios {d}/s_overflow.json", 2, {"{d}/s_overflow.json", "JSON"}},
    {"scenario_settings_not_object", "survey", "--out {d}/out --scenarios {d}/s_settings.json", 2, {"{d}/s_settings.json", "settings"}},
    {"scenario_unknown_id", "survey", "--out {d}/out --scenarios zz", 2, {"zz", "scenario", "a-h"}},
    {"scenario_wrong_extension", "survey", "--out {d}/out --scenarios {d}/field.txt", 2, {"{d}/field.txt", "scenario", ".asc or .json"}},

    // real fields: their recipes ("source" in scenarios/real/*.json) and the .npz data they read
    {"npz_truncated", "make_scenarios", kReal + "{d}/r_trunc.json", 2, {"{d}/trunc.npz", "zip end-of-central-directory record", "truncated"}},
    {"npz_missing_array", "make_scenarios", kReal + "{d}/r_noarray.json", 2, {"{d}/stored.npz", "array 'topo'", "it holds: f4, f8"}},
    {"npz_unsupported_dtype", "make_scenarios", kReal + "{d}/r_dtype.json", 2, {"{d}/unsupported.npz", "array 'complex' descr", "'<c16'"}},
    {"npz_fortran_order", "make_scenarios", kReal + "{d}/r_fortran.json", 2, {"{d}/fortran.npz", "array 'a' fortran_order", "C order"}},
    {"npz_not_a_grid", "make_scenarios", kReal + "{d}/r_1d.json", 2, {"{d}/stored.npz", "array 'f8'", "2-D array"}},
    {"real_unknown_kind", "make_scenarios", kReal + "{d}/r_kind.json", 2, {"{d}/r_kind.json", "source.kind", "'npz', 'r_dataset' or 'raster_file'", "\"zip\""}},
    {"real_crop_outside_raster", "make_scenarios", kReal + "{d}/r_crop.json", 2, {"{d}/r_crop.json", "source.crop", "columns 0..4 inside the 2 × 3 raster"}},
    {"real_crop_incomplete", "make_scenarios", kReal + "{d}/r_nocrop.json", 2, {"{d}/r_nocrop.json", "source.crop.cols", "a whole number >= 2"}},
    {"real_even_vrm_window", "make_scenarios", kReal + "{d}/r_window.json", 2, {"{d}/r_window.json", "source.vrm_window", "odd"}},
    {"real_r_dataset_not_a_name", "make_scenarios", kReal + "{d}/r_rname.json", 2, {"{d}/r_rname.json", "source.dataset", "plain R data set name"}},
    {"real_without_source", "make_scenarios", kReal + "{d}/r_nosource.json", 2, {"{d}/r_nosource.json", "source", "an object"}},
    {"real_missing_recipe", "make_scenarios", kReal + "{d}/nope.json", 2, {"{d}/nope.json", "file"}},
    {"scenario_unknown_real_name", "survey", "--out {d}/out --scenario-dir {d} --scenarios nosuchfield", 2, {"nosuchfield", "scenario", "a-h", "{d}/real/"}},

    // output folders that cannot be written
    {"out_under_proc", "gp_fit", "--out /proc/safepath_x --train {d}/train_good.csv --kernel se", 2, {"/proc/safepath_x", "folder"}},
    {"out_under_regular_file_plan", "plan", "--field {d}/ok.asc --out {d}/regular/p.csv", 2, {"{d}/regular/p.csv", "parent folder"}},
    {"out_under_regular_file_survey", "survey", "--scenarios {d}/ok.asc --out {d}/regular/sub", 2, {"{d}/regular/sub", "folder"}},
    {"out_under_regular_file_follow", "follow", "--path {d}/path_good.csv --out {d}/regular/t.csv", 2, {"{d}/regular/t.csv", "folder"}},
    {"out_under_regular_file_kernel_study", "kernel_rmse", "--scenarios {d}/ok.asc --kernels se --turns 1 --jobs 1 --out {d}/regular/sub --tables {d}/out/tables", 2, {"{d}/regular/sub", "output folder"}},
    {"out_under_proc_path_study", "path_study", "--scenarios {d}/ok.asc --planners astar --alphas 1 --jobs 1 --out /proc/safepath_x --tables {d}/out/tables", 2, {"/proc/safepath_x", "output folder"}},

    // command-line usage (CLI11's checks, same exit status and one line)
    {"unknown_flag", "plan", kPlan + "--field {d}/ok.asc --bogus 1", 2, {"--bogus"}},
    // Range checks say what was expected and what was found, in words.
    {"jobs_zero", "kernel_rmse", kKernelSmall + "--scenarios {d}/ok.asc --jobs 0", 2, {"--jobs: a whole number in [1, 256], found '0'"}},
    {"jobs_fraction", "path_study", "--scenarios {d}/ok.asc --jobs 1.5", 2, {"--jobs: a whole number in [1, 256], found '1.5'"}},
    {"iterations_zero", "path_study", "--scenarios {d}/ok.asc --iterations 0", 2, {"--iterations: a whole number in [1, 1000000]"}},
    {"turns_negative", "survey", "--out {d}/out --scenarios {d}/ok.asc --turns -1", 2, {"--turns: a whole number >= 0, found '-1'"}},
    {"bin_zero", "kernel_rmse", kKernelSmall + "--scenarios {d}/ok.asc --bin 0", 2, {"--bin: a number in [1, 1000], found '0'"}},
    // the nn sensitivity variants (docs/design.md §4.3, nn) and their table
    {"input_frame_unknown", "kernel_rmse", kKernelSmall + "--scenarios {d}/ok.asc --input-frame centered", 2, {"--input-frame: 'centered': raw or centred"}},
    {"refit_box_one", "kernel_rmse", kKernelSmall + "--scenarios {d}/ok.asc --refit-box 1", 2, {"--refit-box: '1': a factor > 1", "or none"}},
    {"refit_box_text", "kernel_rmse", kKernelSmall + "--scenarios {d}/ok.asc --refit-box off", 2, {"--refit-box: 'off': a factor > 1"}},
    {"prediction_unknown", "kernel_rmse", kKernelSmall + "--scenarios {d}/ok.asc --prediction local", 2, {"--prediction: 'local': kernel or exact"}},
    {"nn_variant_without_name", "nn_sensitivity", "--main {d}/nope.csv --variant {d}/v.csv --tables {d}/out", 2, {"--variant: '{d}/v.csv': name=path"}},
    {"nn_main_missing", "nn_sensitivity", "--main {d}/nope.csv --variant x={d}/v.csv --tables {d}/out", 2, {"{d}/nope.csv"}},
    // the stale-report check and the manifest's unit accounting (docs/design.md §4.6)
    {"units_record_missing", "kernel_rmse", kKernelSmall + "--scenarios {d}/ok.asc --check-units --units-record {d}/none.json", 2, {"{d}/none.json: units record: a manifest.json that can be read"}},
    {"check_units_with_merge", "kernel_rmse", kKernelSmall + "--scenarios {d}/ok.asc --check-units --merge", 2, {"--check-units: with --shard, --merge or --list-units"}},
    {"units_record_alone", "path_study", "--scenarios {d}/ok.asc --units-record {d}/m.json", 2, {"--units-record: without --check-units"}},
    {"manifest_since_negative", "manifest", "--out {d}/m.json --since -1", 2, {"--since: a whole number >= 0, found '-1'"}},
    {"threads_negative", "gp_fit", "--out {d}/out --train {d}/train_good.csv --threads -2", 2, {"--threads: a whole number in [0, 256]"}},
    {"grid_size_too_small", "make_scenarios", "--out {d}/out --size 4", 2, {"--size: a whole number in [8, 4096], found '4'"}},
    // scenario families and their realisations (docs/design.md §4.1)
    {"realisation_zero", "make_scenarios", "--out {d}/out --realisations 0", 2, {"--realisations: a whole number >= 1, found '0'"}},
    {"realisation_not_a_list", "make_scenarios", "--out {d}/out --realisations two", 2, {"--realisations: a whole number >= 1, found 'two'"}},
    {"realisation_range_backwards", "make_scenarios", "--out {d}/out --realisations 5-2", 2, {"--realisations: a range a-b with a <= b", "found '5-2'"}},
    {"realisation_manifest_without_check", "make_scenarios", "--out {d}/out --manifest {d}/m.json", 2, {"--manifest: {d}/m.json: --check beside it"}},
    {"realisation_missing_in_manifest", "make_scenarios", "--check --scenarios a --realisations 2 --manifest {d}/ok.json", 2, {"{d}/ok.json: scenarios.a.realisation_hashes.2"}},
    {"family_seed_zero", "kernel_rmse", kKernelSmall + "--scenarios a --seeds 0", 2, {"scenario a: realisation 0: a realisation >= 1"}},
    {"field_mode_unknown", "kernel_rmse", kKernelSmall + "--scenarios {d}/ok.asc --fields some", 2, {"--fields"}},
    {"field_mode_unknown_paths", "path_study", "--scenarios {d}/ok.asc --fields some", 2, {"--fields"}},
    {"time_step_too_large", "follow", "--out {d}/out/t.csv --path {d}/path_good.csv --dt 1", 2, {"--dt: a number in (0, 0.05], found '1'"}},
    {"time_step_not_a_number", "turning_circle", "--dt fast", 2, {"--dt: a number in (0, 0.05], found 'fast'"}},
    {"negative_vessel_length", "follow", "--out {d}/out/t.csv --path {d}/path_good.csv --length -6", 2, {"--length: a number in [1, 1000], found '-6'"}},

    // Every flag, every value (issue 32; docs/design.md §5, Flags): the rules of
    // the shared command-line layer (app/cli.hpp), for every driver alike.
    // 1. A negative number never wraps around into an unsigned flag, nor does
    //    any spelling CLI11 would read otherwise (octal, hex, beyond 64 bits).
    {"seed_negative_study", "kernel_rmse", kKernelSmall + "--scenarios {d}/ok.asc --seeds -1", 2, {"--seeds: a whole number >= 0 (decimal digits, no sign), found '-1'"}},
    {"seed_negative_plan", "plan", kPlan + "--field {d}/ok.asc --seed -1", 2, {"--seed: a whole number >= 0 (decimal digits, no sign), found '-1'"}},
    {"iterations_negative_plan", "plan", kPlan + "--field {d}/ok.asc --iterations -1", 2, {"--iterations: a whole number in [1, 1000000], found '-1'"}},
    {"ordering_seed_negative", "kernel_rmse", kKernelSmall + "--scenarios {d}/ok.asc --ordering-seed -3", 2, {"--ordering-seed", "no sign", "'-3'"}},
    {"seed_beyond_64_bits", "path_study", kStudy + "--scenarios {d}/ok.asc --seeds 18446744073709551616", 2, {"--seeds", "at most 64 bits", "'18446744073709551616'"}},
    {"turns_beyond_int", "survey", "--out {d}/out --scenarios {d}/ok.asc --turns 99999999999", 2, {"--turns: a whole number the flag can hold (32 bits at most), found '99999999999'"}},
    {"seed_octal", "vecchia_convergence", "--scenario {d}/ok.asc --out {d}/out --tables {d}/out/t --seed 010", 2, {"--seed", "no leading zero", "'010'"}},
    {"seed_hex", "survey", "--out {d}/out --scenarios {d}/ok.asc --seeds 0x10", 2, {"--seeds", "decimal digits", "'0x10'"}},
    {"seed_plus_sign", "plan", kPlan + "--field {d}/ok.asc --seed +1", 2, {"--seed", "no sign", "'+1'"}},
    {"manifest_seed_negative", "manifest", "--out {d}/out/m.json --scenarios {d}/ok.asc --seeds 1,-1", 2, {"--seeds: a whole number >= 0", "no sign", "found '-1'"}},
    {"realisation_negative", "make_scenarios", "--out {d}/out --realisations -2", 2, {"--realisations: a whole number >= 1, found '-2'"}},
    // 2. A list takes each item once: a repeat would run its work twice and
    //    write its rows twice (and count them twice in the merged tables).
    {"seeds_repeated", "kernel_rmse", kKernelSmall + "--scenarios {d}/ok.asc --seeds 1,2,1", 2, {"--seeds: each item once, found '1' twice"}},
    {"kernels_repeated", "kernel_rmse", kStudy + "--scenarios {d}/ok.asc --turns 1 --kernels se,nn,se", 2, {"--kernels: 'se': each item once"}},
    {"snapshot_kernels_repeated", "kernel_rmse", kKernelSmall + "--scenarios {d}/ok.asc --snapshot-kernels nn,nn", 2, {"--snapshot-kernels: 'nn': each item once"}},
    {"kernels_repeated_convergence", "vecchia_convergence", "--scenario {d}/ok.asc --out {d}/out --tables {d}/out/t --kernels matern3,matern3", 2, {"--kernels: 'matern3': each item once"}},
    {"alphas_repeated_by_value", "path_study", kStudy + "--scenarios {d}/ok.asc --planners astar --alphas 1,1.0", 2, {"--alphas: each item once, found '1.0' twice"}},
    {"planners_repeated", "path_study", kStudy + "--scenarios {d}/ok.asc --planners astar,astar", 2, {"--planners: each item once, found 'astar' twice"}},
    {"scenarios_repeated", "kernel_rmse", kKernelSmall + "--scenarios {d}/ok.asc,{d}/ok.asc", 2, {"--scenarios: each item once, found '{d}/ok.asc' twice"}},
    {"kernels_none_convergence", "vecchia_convergence", "--scenario {d}/ok.asc --out {d}/out --tables {d}/out/t --kernels ''", 2, {"--kernels: '': at least one kernel"}},
    {"neighbours_repeated", "vecchia_convergence", "--scenario {d}/ok.asc --out {d}/out --tables {d}/out/t --neighbours 5,5", 2, {"--neighbours: each item once, found '5' twice"}},
    {"list_empty_item", "path_study", kStudy + "--scenarios {d}/ok.asc --planners astar,,rrtstar", 2, {"--planners: a list without empty items"}},
    {"list_trailing_comma", "kernel_rmse", kKernelSmall + "--scenarios {d}/ok.asc --seeds 1,", 2, {"--seeds: a list without empty items, found '1,'"}},
    {"variant_repeated", "nn_sensitivity", "--main {d}/k.csv --variant x={d}/v.csv --variant x={d}/v.csv --tables {d}/out", 2, {"--variant: each item once, found 'x={d}/v.csv' twice"}},
    {"realisations_overlap", "make_scenarios", "--out {d}/out --realisations 1-3,2", 2, {"--realisations: each item once, found '2' twice"}},
    {"realisations_range_too_wide", "make_scenarios", "--out {d}/out --realisations 1-5000", 2, {"--realisations: a range a-b", "at most 1000 items", "found '1-5000'"}},
    {"study_seeds_range_backwards", "kernel_rmse", "--quick --out {d}/out --seeds 3-1", 2, {"--seeds: a range a-b", "found '3-1'"}},
    {"family_ids_repeated", "make_scenarios", "--out {d}/out --scenarios aba", 2, {"--scenarios: 'a': each item once"}},
    {"manifest_seeds_repeated", "manifest", "--out {d}/out/m.json --scenarios {d}/ok.asc --seeds 1,2,1", 2, {"--seeds: each item once, found '1' twice"}},
    // 3. No NaN or Inf as a result or as a value: a fit that overflows is an
    //    error naming the stage and the input, never a "nlml,nan" row.
    {"fit_overflows_in_estimation", "gp_fit", "--out {d}/out --train {d}/train_huge.csv --kernel se --optimize", 2, {"{d}/train_huge.csv: estimation: start_nlml inf", "a finite number", "--optimize"}},
    {"fit_overflows", "gp_fit", "--out {d}/out --train {d}/train_huge.csv --kernel se", 2, {"{d}/train_huge.csv: fit: nlml inf", "a finite number"}},
    {"bin_nan", "kernel_rmse", kKernelSmall + "--scenarios {d}/ok.asc --bin nan", 2, {"--bin: a number in [1, 1000], found 'nan'"}},
    {"lane_spacing_infinite", "survey", "--out {d}/out --scenarios {d}/ok.asc --lane-spacing inf", 2, {"--lane-spacing: a number in [1, 1000], found 'inf'"}},
    {"max_factor_overflow", "gp_fit", "--out {d}/out --train {d}/train_good.csv --max-factor 1e400", 2, {"--max-factor: a number >= 0, found '1e400'"}},
    {"start_heading_nan", "follow", "--out {d}/out/t.csv --path {d}/path_good.csv --start-heading nan", 2, {"--start-heading: a finite number, found 'nan'"}},
    {"alphas_nan_in_study", "path_study", kStudy + "--scenarios {d}/ok.asc --planners astar --alphas 0,nan", 2, {"--alphas: a finite number, found 'nan'"}},
    // 4. A value out of range is refused, never clamped.
    {"turns_beyond_survey", "survey", "--out {d}/out --scenarios {d}/ok.asc --turns 99", 2, {"--turns: 99: at most 8, the legs of the survey over scenario ok"}},
    {"turns_beyond_survey_study", "kernel_rmse", kStudy + "--scenarios {d}/ok.asc --kernels se --turns 9", 2, {"--turns: 9: at most 8, the legs of the survey over scenario ok"}},
    {"snapshot_turn_beyond_run", "kernel_rmse", kKernelSmall + "--scenarios {d}/ok.asc --snapshot-turn 2", 2, {"--snapshot-turn: 2: at most 1, the run's last turn over scenario ok"}},
    // Every value that sets the amount of work has an upper bound (app/cli.hpp, kMax*).
    {"iterations_beyond_bound", "plan", kPlan + "--field {d}/ok.asc --planner rrtstar --iterations 1000001", 2, {"--iterations: a whole number in [1, 1000000], found '1000001'"}},
    {"turning_radius_beyond_bound", "plan", kPlan + "--field {d}/ok.asc --planner rrtstar --turning-radius 1e6", 2, {"--turning-radius: a number in [0, 1000], found '1e6'"}},
    {"dilation_beyond_bound", "path_study", kStudy + "--scenarios {d}/ok.asc --dilation 5000", 2, {"--dilation: a number in [0, 1000], found '5000'"}},
    {"lane_spacing_below_bound", "kernel_rmse", kKernelSmall + "--scenarios {d}/ok.asc --lane-spacing 0.01", 2, {"--lane-spacing: a number in [1, 1000], found '0.01'"}},
    {"draws_beyond_bound", "survey_study", kStudy + "--scenarios {d}/ok.asc --draws 100000", 2, {"--draws: a whole number in [2, 10000], found '100000'"}},
    {"gp_threads_beyond_bound", "survey_study", kStudy + "--scenarios {d}/ok.asc --gp-threads 1000", 2, {"--gp-threads: a whole number in [0, 256], found '1000'"}},
    {"time_limit_beyond_bound", "follow", "--out {d}/out/t.csv --path {d}/path_good.csv --time-limit 1e9", 2, {"--time-limit: a number in [0, 86400], found '1e9'"}},
    {"hull_length_too_small", "path_study", kStudy + "--scenarios {d}/ok.asc --vessel-length 0.001", 2, {"--vessel-length: a number in [1, 1000], found '0.001'"}},
    // Found by the command-line fuzzer (scripts/cli_fuzz.py): a hull of 1.8e19 m
    // ran the turning circle for ever (its simulated time grows as sqrt(L)).
    {"fuzz_hull_length_huge", "turning_circle", "--length 18446744073709551616", 2, {"--length: a number in [1, 1000], found '18446744073709551616'"}},
    {"fuzz_truth_empty", "plan", kPlan + "--field {d}/ok.asc --truth ''", 2, {"--truth: '': a ground-truth field (.asc)"}},
    {"fuzz_sensitivity_length_huge", "path_study", kStudy + "--scenarios {d}/ok.asc --sensitivity-lengths 24,1e19", 2, {"--sensitivity-lengths: a number in [1, 1000], found '1e19'"}},
    {"missing_required_flag", "gp_fit", "--out {d}/out", 2, {"--train"}},
    // The online survey study (docs/design.md §4.11).
    {"survey_epsilon_zero", "survey_study", kStudy + "--scenarios {d}/ok.asc --epsilon 0", 2, {"--epsilon", "(0, 1]", "'0'"}},
    {"survey_epsilon_above_one", "survey_study", kStudy + "--scenarios {d}/ok.asc --epsilon 1.5", 2, {"--epsilon", "'1.5'"}},
    {"survey_delta_negative", "survey_study", kStudy + "--scenarios {d}/ok.asc --delta -0.1", 2, {"--delta", "> 0", "'-0.1'"}},
    {"survey_budget_zero", "survey_study", kStudy + "--scenarios {d}/ok.asc --budget-fraction 0", 2, {"--budget-fraction", "(0, 1]"}},
    {"survey_budget_not_a_number", "survey_study", kStudy + "--scenarios {d}/ok.asc --budget-fraction half", 2, {"--budget-fraction", "'half'"}},
    {"survey_unknown_strategy", "survey_study", kStudy + "--scenarios {d}/ok.asc --strategies variance,zigzag", 2, {"--strategies", "zigzag", "path_aware"}},
    {"survey_too_few_draws", "survey_study", kStudy + "--scenarios {d}/ok.asc --draws 1", 2, {"--draws", "in [2, 10000]"}},
    {"survey_unknown_kernel", "survey_study", kStudy + "--scenarios {d}/ok.asc --kernels foo", 2, {"--kernels", "foo"}},
    {"survey_tables_only_without_study", "survey_study", kStudy + "--tables-only", 2, {"survey_study.csv"}},
};

class BadInput : public ::testing::TestWithParam<Case> {};

TEST_P(BadInput, ExitsWithOneLineNamingTheInput) {
  const Case& c = GetParam();
  TempDir dir;
  write_fixtures(dir);
  const std::string d = dir.path().string();
  const RunResult r = run_tool(c.tool, expand(c.args, d), dir);
  EXPECT_EQ(r.exit_code, c.exit_code) << r.err;

  // Exactly one line says what went wrong (progress lines may precede it).
  std::vector<std::string> error_lines;
  std::istringstream lines(r.err);
  for (std::string line; std::getline(lines, line);)
    if (line.find(c.exit_code == 2 ? ": error: " : "no path") != std::string::npos) error_lines.push_back(line);
  ASSERT_EQ(error_lines.size(), 1u) << r.err;
  EXPECT_EQ(error_lines[0].rfind(std::string(c.tool) + ":", 0), 0u) << "starts with the program: " << error_lines[0];
  for (const std::string& m : c.mentions)
    EXPECT_NE(error_lines[0].find(expand(m, d)), std::string::npos) << "'" << expand(m, d) << "' in: " << error_lines[0];

  if (!c.outputs_allowed && fs::exists(d + "/out")) {
    for (const auto& e : fs::recursive_directory_iterator(d + "/out"))
      EXPECT_FALSE(e.is_regular_file()) << "bad input left an output: " << e.path();
  }
}

INSTANTIATE_TEST_SUITE_P(Catalogue, BadInput, ::testing::ValuesIn(kCatalogue),
                         [](const ::testing::TestParamInfo<Case>& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace safepath::testing
