// The scenario families (docs/design.md §4.1): realisation 1 is the committed
// grid, the others are new fields of the same kind, each reproducible and a
// safe-path problem, and study seed k runs on realisation k.
#include <gtest/gtest.h>

#include "safepath/field/esri_ascii.hpp"
#include "safepath/field/resolution.hpp"
#include "safepath/core/error.hpp"
#include "safepath/scenario/family.hpp"
#include "safepath/scenario/generator.hpp"
#include "safepath/scenario/scenario.hpp"
#include "support/temp_dir.hpp"

using namespace safepath;
using namespace safepath::scenario;

namespace {

double mean_abs_difference(const field::Field& a, const field::Field& b) {
  double d = 0;
  for (std::size_t i = 0; i < a.size(); ++i) d += std::abs(a.values()[i] - b.values()[i]);
  return d / static_cast<double>(a.size());
}

}  // namespace

TEST(Families, RealisationOneIsTheCommittedGrid) {
  for (const auto& info : builtin_scenarios()) {
    const std::string path = std::string(SAFEPATH_SCENARIO_DIR) + "/" + info.id + ".asc";
    EXPECT_EQ(field::format_asc(generate_realisation(info.id, 1)), safepath::testing::slurp(path)) << info.id;
    const Scenario s = load_study_field(std::string(1, info.id), 1, SAFEPATH_SCENARIO_DIR);
    EXPECT_EQ(field::format_asc(s.truth), safepath::testing::slurp(path)) << info.id;
    EXPECT_EQ(s.realisation, 1u);
  }
}

TEST(Families, SlowOtherRealisationsDifferAndRegenerateByteForByte) {
  for (const auto& info : builtin_scenarios()) {
    std::vector<field::Field> seen{generate_realisation(info.id, 1)};
    for (std::uint64_t r = 2; r <= 5; ++r) {
      const field::Field f = generate_realisation(info.id, r);
      EXPECT_EQ(field::format_asc(f), field::format_asc(generate_realisation(info.id, r))) << info.id << " #" << r;
      EXPECT_GE(f.min_value(), 0.0);
      EXPECT_LE(f.max_value(), 1.0);
      for (const auto& other : seen) EXPECT_GT(mean_abs_difference(f, other), 0.005) << info.id << " #" << r;
      seen.push_back(f);
    }
  }
}

TEST(Families, StudySeedKRunsOnRealisationK) {
  const Scenario s = load_study_field("c", 3, SAFEPATH_SCENARIO_DIR);
  EXPECT_EQ(s.id, "c");
  EXPECT_EQ(s.realisation, 3u);
  EXPECT_EQ(field::format_asc(s.truth), field::format_asc(generate_realisation('c', 3)));
  // Named by its path, the family is still the family (ids a-f are reserved).
  const Scenario by_path = load_study_field(std::string(SAFEPATH_SCENARIO_DIR) + "/c.json", 3);
  EXPECT_EQ(field::format_asc(by_path.truth), field::format_asc(s.truth));
  // A fixed field is the same whatever the seed.
  safepath::testing::TempDir dir;
  const std::string copy = dir.path().string() + "/mine.asc";
  field::write_asc(copy, generate_realisation('b', 1, 32, 32));
  EXPECT_EQ(field::format_asc(load_study_field(copy, 7).truth), field::format_asc(load_study_field(copy, 1).truth));
  EXPECT_FALSE(is_family("mine"));
  EXPECT_EQ(field_label("a", 3), "a#3");
  EXPECT_EQ(field_label("volcano", 3), "volcano");
}

TEST(Families, KeepTheirCharacterOverRealisations) {
  for (std::uint64_t r = 1; r <= 5; ++r) {
    // c: the ridges are obstacles (> 0.9) over a good part of the field.
    const field::Field c = generate_realisation('c', r);
    long high = 0;
    for (double v : c.values()) high += v > 0.9;
    EXPECT_GT(high, static_cast<long>(c.size() / 12)) << "c #" << r;
    // The features a family declares sub-bin carry most of what 5 m bins
    // miss; the others are resolvable (wavelengths of two bins or more).
    for (const auto& info : builtin_scenarios()) {
      const double share = field::sub_bin_variance_share(generate_realisation(info.id, r), 5.0);
      if (info.sub_bin_features.empty())
        EXPECT_LT(share, 0.12) << info.id << " #" << r;
      else
        EXPECT_GT(share, 0.2) << info.id << " #" << r;
    }
  }
}

TEST(Families, SubBinShareOfKnownFields) {
  field::Field flat(20, 20, 1.0, 0, 0, 0.4);
  EXPECT_EQ(field::sub_bin_variance_share(flat, 5.0), 0.0);
  // Constant within each 5 m bin: nothing is lost.
  field::Field blocks(20, 20, 1.0);
  for (int r = 0; r < 20; ++r)
    for (int c = 0; c < 20; ++c) blocks.at(c, r) = ((c / 5) + (r / 5)) % 2;
  EXPECT_NEAR(field::sub_bin_variance_share(blocks, 5.0), 0.0, 1e-12);
  // A checkerboard of 1 m cells lies wholly below the bins, but for each
  // bin's imbalance (13 cells of one colour, 12 of the other): 1 - 1/625.
  field::Field checker(20, 20, 1.0);
  for (int r = 0; r < 20; ++r)
    for (int c = 0; c < 20; ++c) checker.at(c, r) = (c + r) % 2;
  EXPECT_NEAR(field::sub_bin_variance_share(checker, 5.0), 1.0 - 1.0 / 625.0, 1e-9);
  EXPECT_THROW(field::sub_bin_variance_share(checker, 2.5), core::InputError);
}

TEST(Families, BadRealisationsAreClearErrors) {
  EXPECT_THROW(generate_realisation('a', 0), core::InputError);
  EXPECT_THROW(generate_realisation('z', 2), core::InputError);
  EXPECT_THROW(load_study_field("a", 0, SAFEPATH_SCENARIO_DIR), core::InputError);
  Scenario fixed;
  fixed.id = "mine";
  EXPECT_THROW(realisation_of(fixed, 2), core::InputError);
}

// The cluster a field counts in: its family, or its raster (the id up to the
// first '_'); a name that starts with or has no '_' is its own.
TEST(Families, ClusterIsTheFamilyOrTheRasterAWindowComesFrom) {
  EXPECT_EQ(cluster_of("c"), "c");
  EXPECT_EQ(cluster_of("volcano"), "volcano");
  EXPECT_EQ(cluster_of("etopo_hawaii"), "etopo");
  EXPECT_EQ(cluster_of("etopo_azores"), cluster_of("etopo_atlantic"));
  EXPECT_NE(cluster_of("prism_sierra"), cluster_of("etopo_hawaii"));
  EXPECT_EQ(cluster_of("_odd"), "_odd");
  EXPECT_EQ(cluster_of("ab"), "ab");  // two letters: not a family, its own
}

// A kernel or path study runs a fixed field once (its first seed), every seed
// of a family, and every seed of anything under --fields fixed.
TEST(Families, AFixedFieldRunsOnceAFamilyEverySeed) {
  EXPECT_TRUE(study_runs_seed("volcano", 0, FieldMode::Realisations));
  EXPECT_FALSE(study_runs_seed("volcano", 1, FieldMode::Realisations));
  EXPECT_FALSE(study_runs_seed("my/own.asc", 4, FieldMode::Realisations));
  EXPECT_TRUE(study_runs_seed("c", 4, FieldMode::Realisations));
  EXPECT_TRUE(study_runs_seed("volcano", 3, FieldMode::Fixed));
}
