#include "safepath/scenario/scenario.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "safepath/field/esri_ascii.hpp"
#include "safepath/core/atomic_file.hpp"
#include "safepath/core/error.hpp"
#include "safepath/scenario/generator.hpp"
#include "support/temp_dir.hpp"

namespace safepath::scenario {
namespace {

using safepath::testing::TempDir;

// Fraction of horizontally/vertically adjacent cell pairs that differ by more
// than `jump`: a crude measure of sharp boundaries.
double edge_fraction(const field::Field& f, double jump) {
  long edges = 0, pairs = 0;
  for (int r = 0; r < f.rows(); ++r)
    for (int c = 0; c < f.cols(); ++c) {
      if (c + 1 < f.cols()) edges += std::abs(f.at(c, r) - f.at(c + 1, r)) > jump, ++pairs;
      if (r + 1 < f.rows()) edges += std::abs(f.at(c, r) - f.at(c, r + 1)) > jump, ++pairs;
    }
  return static_cast<double>(edges) / pairs;
}

TEST(Scenarios, CommittedGridsRegenerateByteForByte) {
  for (const auto& info : builtin_scenarios()) {
    const std::string path = std::string(SAFEPATH_SCENARIO_DIR) + "/" + info.id + ".asc";
    EXPECT_EQ(field::format_asc(generate_scenario(info.id)), safepath::testing::slurp(path))
        << "scenario " << info.id << " no longer reproduces " << path;
  }
}

TEST(Scenarios, AreUnitRangeAndDistinct) {
  std::vector<field::Field> fields;
  for (const auto& info : builtin_scenarios()) {
    fields.push_back(generate_scenario(info.id, 96, 96));
    EXPECT_GE(fields.back().min_value(), 0.0);
    EXPECT_LE(fields.back().max_value(), 1.0);
    EXPECT_GT(fields.back().max_value() - fields.back().min_value(), 0.3) << info.id << " is nearly flat";
  }
  for (std::size_t i = 0; i < fields.size(); ++i)
    for (std::size_t j = i + 1; j < fields.size(); ++j) {
      double diff = 0;
      for (std::size_t k = 0; k < fields[i].size(); ++k) diff += std::abs(fields[i].values()[k] - fields[j].values()[k]);
      EXPECT_GT(diff / fields[i].size(), 0.05) << "scenarios " << i << " and " << j << " look alike";
    }
}

TEST(Scenarios, HaveTheCharacterTheyAreNamedFor) {
  const auto a = generate_scenario('a'), c = generate_scenario('c'), d = generate_scenario('d');
  const auto e = generate_scenario('e'), f = generate_scenario('f');
  // Sharp edges (a, c, e, f) versus smooth variation (d): jumps of 0.2 in 1 m.
  for (const auto* sharp : {&a, &c, &e, &f}) EXPECT_GT(edge_fraction(*sharp, 0.2), 1e-3);
  EXPECT_EQ(edge_fraction(d, 0.05), 0.0);
  // c: the ridges are obstacles (> 0.9) over a good part of the field.
  long high = 0;
  for (double v : c.values()) high += v > 0.9;
  EXPECT_GT(high, static_cast<long>(c.size() / 10));
}

TEST(Scenarios, UnknownIdIsAClearError) {
  EXPECT_THROW(builtin_scenario('z'), core::InputError);
  EXPECT_THROW(load_scenario("z", SAFEPATH_SCENARIO_DIR), core::InputError);
}

// The library itself names no source tree: ids resolve in $SAFEPATH_SCENARIO_DIR,
// else in the installed share/safepath/scenarios.
TEST(ScenarioFiles, DefaultFolderIsTheEnvironmentsOrTheInstalledOne) {
  const char* saved = std::getenv("SAFEPATH_SCENARIO_DIR");
  const std::string before = saved ? saved : "";
  ::unsetenv("SAFEPATH_SCENARIO_DIR");
  const std::string installed = default_scenario_dir();
  EXPECT_EQ(installed.substr(installed.size() - std::string("/share/safepath/scenarios").size()),
            "/share/safepath/scenarios");
  TempDir dir;
  dir.write("c.json", core::read_file(std::string(SAFEPATH_SCENARIO_DIR) + "/c.json"));
  dir.write("c.asc", core::read_file(std::string(SAFEPATH_SCENARIO_DIR) + "/c.asc"));
  ::setenv("SAFEPATH_SCENARIO_DIR", dir.path().c_str(), 1);
  EXPECT_EQ(default_scenario_dir(), dir.path().string());
  EXPECT_EQ(load_scenario("c").grid_path, dir.path().string() + "/c.asc");
  ::setenv("SAFEPATH_SCENARIO_DIR", "", 1);  // empty counts as unset
  EXPECT_EQ(default_scenario_dir(), installed);
  if (saved) ::setenv("SAFEPATH_SCENARIO_DIR", before.c_str(), 1); else ::unsetenv("SAFEPATH_SCENARIO_DIR");
}

TEST(ScenarioFiles, BuiltinsLoadWithDefaultCornersAndHeadings) {
  const Scenario s = load_scenario("c", SAFEPATH_SCENARIO_DIR);
  EXPECT_EQ(s.id, "c");
  EXPECT_EQ(s.truth.cols(), 256);
  EXPECT_DOUBLE_EQ(s.start.x, 10);
  EXPECT_DOUBLE_EQ(s.start.y, 10);
  EXPECT_DOUBLE_EQ(s.goal.x, 246);
  EXPECT_DOUBLE_EQ(s.goal.y, 246);
  EXPECT_NEAR(s.start.heading, std::atan(1.0), 1e-9);
}

TEST(ScenarioFiles, AUserAscIsAScenario) {
  TempDir dir;
  field::Field f(20, 10, 2.0, 0, 0, 0.3);
  field::write_asc(dir.file("mine.asc"), f);
  const Scenario s = load_scenario(dir.file("mine.asc"));
  EXPECT_EQ(s.id, "mine");
  EXPECT_DOUBLE_EQ(s.goal.x, 30);
  EXPECT_DOUBLE_EQ(s.goal.y, 10);
}

// A bare name is a real field under <dir>/real/: its .json first, else its .asc.
TEST(ScenarioFiles, ABareNameResolvesUnderReal) {
  TempDir dir;
  std::filesystem::create_directories(dir.path() / "real");
  field::write_asc(dir.file("real/mine.asc"), field::Field(40, 40, 1.0, 0, 0, 0.3));
  const Scenario from_asc = load_scenario("mine", dir.path().string());
  EXPECT_EQ(from_asc.id, "mine");
  EXPECT_EQ(from_asc.grid_path, dir.file("real/mine.asc"));
  EXPECT_DOUBLE_EQ(from_asc.goal.x, 30);  // the defaults
  dir.write("real/mine.json", R"({"id": "mine", "name": "Mine", "grid": "mine.asc", "goal": {"x": 20, "y": 25}})");
  const Scenario from_json = load_scenario("mine", dir.path().string());
  EXPECT_EQ(from_json.name, "Mine");
  EXPECT_DOUBLE_EQ(from_json.goal.y, 25);
  try {
    load_scenario("nosuchfield", dir.path().string());
    ADD_FAILURE() << "an unknown name was accepted";
  } catch (const core::InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("nosuchfield: scenario: an id a-h"), std::string::npos) << m;
    EXPECT_NE(m.find(dir.path().string() + "/real/ (its .json or .asc)"), std::string::npos) << m;
  }
}

TEST(ScenarioFiles, JsonOverridesStartGoalAndKeepsSettings) {
  TempDir dir;
  field::write_asc(dir.file("g.asc"), field::Field(50, 50, 1.0, 0, 0, 0.2));
  dir.write("s.json", R"({"grid": "g.asc", "name": "test", "start": {"x": 5, "y": 6, "heading_deg": 90},
                         "goal": {"x": 40, "y": 45}, "settings": {"lane_spacing_m": 4}})");
  const Scenario s = load_scenario(dir.file("s.json"));
  EXPECT_EQ(s.name, "test");
  EXPECT_DOUBLE_EQ(s.start.y, 6);
  EXPECT_NEAR(s.start.heading, std::acos(-1.0) / 2, 1e-12);
  EXPECT_DOUBLE_EQ(s.goal.x, 40);
  EXPECT_EQ(s.settings["lane_spacing_m"].get<double>(), 4);
}

TEST(ScenarioFiles, BadFilesNameTheFileAndField) {
  TempDir dir;
  field::write_asc(dir.file("g.asc"), field::Field(50, 50, 1.0, 0, 0, 0.2));
  auto message = [&](const std::string& json) {
    const auto path = dir.write("bad.json", json);
    try {
      load_scenario(path);
    } catch (const core::InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message("{not json").find("JSON"), std::string::npos);
  EXPECT_NE(message("[]").find("object"), std::string::npos);
  EXPECT_NE(message("{}").find("grid"), std::string::npos);
  EXPECT_NE(message(R"({"grid": "missing.asc"})").find("missing.asc"), std::string::npos);
  EXPECT_NE(message(R"({"grid": "g.asc", "start": {"x": 500, "y": 1}})").find("start"), std::string::npos);
  EXPECT_NE(message(R"({"grid": "g.asc", "goal": {"x": "a", "y": 1}})").find("goal.x"), std::string::npos);
  EXPECT_NE(message(R"({"grid": "g.asc", "settings": 3})").find("settings"), std::string::npos);
  EXPECT_NE(message(R"({"grid": "g.asc"})").find("accepted"), std::string::npos);
  EXPECT_THROW(load_scenario(dir.file("nope.json")), core::InputError);
  EXPECT_THROW(load_scenario(dir.file("field.txt")), core::InputError);
}

}  // namespace
}  // namespace safepath::scenario
