// scripts/compare_reports.py: two reports folders' verdicts side by side. A
// changed verdict, a moved headline number and a row only one side has must
// each be listed; numbers equal to 4 significant digits count as the same;
// a folder without tables/ is one line and a failure.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "support/temp_dir.hpp"

namespace {

using safepath::testing::run_command;
using safepath::testing::slurp;
using safepath::testing::TempDir;

const std::string kScript = "/usr/bin/python3 " + std::string(SAFEPATH_SOURCE_DIR) + "/scripts/compare_reports.py";

TEST(CompareReports, ListsChangedVerdictsNumbersAndOneSidedRows) {
  TempDir dir;
  std::filesystem::create_directories(dir.file("old/tables"));
  std::filesystem::create_directories(dir.file("new/tables"));
  const std::string head = "claim,paper,found,verdict,seeds_holding,exception,margin,sign_p\n";
  dir.write("old/tables/kernel_claims.csv", head +
                                                "K1,p,lowest in a,holds as stated,5 of 5,0 of 5,0.123456,0.031\n"
                                                "K2,p,same text,does not hold,0 of 5,0 of 5,0.5,0.031\n"
                                                "K3,p,gone,holds as stated,5 of 5,0 of 5,1,0.031\n");
  dir.write("new/tables/kernel_claims.csv", head +
                                                "K1,p,lowest in a,holds as stated,5 of 5,0 of 5,0.1234561,0.031\n"
                                                "K2,p,same text,holds as stated,0 of 5,0 of 5,0.6,0.031\n");
  dir.write("old/tables/vecchia.md", "| a |\n\n**beats it in 30 of 30 pairs**\n");
  dir.write("new/tables/vecchia.md", "| a |\n\n**beats it in 29 of 30 pairs**\n");
  const auto r = run_command(kScript + " --before " + dir.file("old") + " --after " + dir.file("new") + " --out " +
                                 dir.file("cmp.md"),
                             dir, "compare");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string md = slurp(dir.file("cmp.md"));
  EXPECT_NE(md.find("| K2 | verdict | does not hold | holds as stated |"), std::string::npos) << md;
  EXPECT_NE(md.find("| K2 | margin | 0.5 | 0.6 |"), std::string::npos) << md;
  EXPECT_EQ(md.find("| K1 | margin"), std::string::npos) << md;  // 4 significant digits agree
  EXPECT_NE(md.find("| K3 | (row) | present | – |"), std::string::npos) << md;
  EXPECT_NE(md.find("- before: **beats it in 30 of 30 pairs**"), std::string::npos) << md;
  EXPECT_NE(md.find("- after: **beats it in 29 of 30 pairs**"), std::string::npos) << md;
  EXPECT_NE(md.find("`path_claims.csv`: in neither folder"), std::string::npos) << md;
  // K1: found, verdict, seeds_holding, exception kept; K2: verdict changed.
  EXPECT_NE(md.find("**`kernel_claims.csv`**: 7 of 8 verdicts and texts the same"), std::string::npos) << md;
}

TEST(CompareReports, AFolderWithoutTablesIsOneLineAndAFailure) {
  TempDir dir;
  std::filesystem::create_directories(dir.file("new/tables"));
  dir.write("new/tables/kernel_claims.csv", "claim,verdict\n");
  const auto r = run_command(kScript + " --before " + dir.file("missing") + " --after " + dir.file("new") + " --out " +
                                 dir.file("cmp.md"),
                             dir, "missing");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("missing: tables/: expected a reports folder"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir.file("cmp.md")));
}

}  // namespace
