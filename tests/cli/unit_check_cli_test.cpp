// The stale-report check (--check-units, core/sweep.hpp; scripts/reproduce
// --check): a study forms its settings key and unit names by its own code and
// compares them with the saved units, computing nothing.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "safepath/core/hash.hpp"
#include "safepath/core/sweep.hpp"
#include "safepath/core/unit_store.hpp"
#include "support/temp_dir.hpp"

namespace safepath {
namespace {

using testing::slurp;
using testing::TempDir;
namespace fs = std::filesystem;

struct Output {
  int exit_code;
  std::string out, err;
};

Output run(const std::string& tool, const std::string& args, const TempDir& dir) {
  const std::string out = dir.file(tool + ".out"), err = dir.file(tool + ".err");
  const int status = std::system((std::string(SAFEPATH_BINARY_DIR) + "/bench/" + tool + " " + args + " >" + out +
                                  " 2>" + err).c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
}

int lines(const std::string& text) { return static_cast<int>(std::count(text.begin(), text.end(), '\n')); }

const std::string kStudy = "--scenarios b --kernels se --seeds 1 --turns 2 --bin 10 --no-regret --gp-threads 1 --jobs 1 ";

// The files of the kernel study's one unit (rows and timing), by name.
std::vector<fs::path> unit_files(const std::string& units) {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(units))
    if (e.path().extension() == ".csv") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

class UnitCheck : public ::testing::Test {
 protected:
  void SetUp() override {
    out_ = dir_.file("run");
    const Output r = run("kernel_rmse", kStudy + "--out " + out_ + "/data --tables " + out_ + "/tables", dir_);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    units_ = out_ + "/data/units/kernel_rmse";
    ASSERT_EQ(unit_files(units_).size(), 2u);  // rows + timing
  }
  Output check(const std::string& extra = "") {
    return run("kernel_rmse", kStudy + extra + "--check-units --out " + out_ + "/data --tables " + out_ + "/tables", dir_);
  }
  TempDir dir_;
  std::string out_, units_;
};

TEST_F(UnitCheck, PassesOnUnitsSavedUnderTheseSettingsAndWritesNothing) {
  fs::remove(out_ + "/data/kernel_rmse.csv");
  const Output r = check();
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find("2 unit files, 0 stale, 0 missing"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out_ + "/data/kernel_rmse.csv")) << "a check assembles nothing";
}

TEST_F(UnitCheck, OtherSettingsFailNamingTheFileAndTheDifference) {
  // The same study recording every 2nd turn: HEAD's key says eval_every=2, the units eval_every=1.
  const Output r = check("--eval-every 2 ");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_EQ(lines(r.out), 2) << r.out;  // one line per stale unit file
  for (const auto& f : unit_files(units_)) {
    EXPECT_NE(r.out.find(f.filename().string() + ": stale: settings differ from HEAD's: eval_every=1 -> 2\n"),
              std::string::npos)
        << r.out;
  }
}

TEST_F(UnitCheck, AnAlteredKeyInAUnitsRecordFailsWithTheChangedWord) {
  // A unit computed by an older version of the code: its record names another
  // settings key and its name that key's hash.
  for (const auto& f : unit_files(units_)) {
    const auto rec = core::read_record(f.string());
    ASSERT_TRUE(rec);
    const std::string old_key = std::regex_replace(rec->settings, std::regex("kernel_rmse v[0-9]+"), "kernel_rmse v0");
    ASSERT_NE(old_key, rec->settings);
    const std::string hash = core::hex64(core::fnv1a64(old_key)).substr(0, 12);
    const std::string name = f.filename().string();
    const fs::path moved = f.parent_path() / (name.substr(0, name.size() - 16) + hash + ".csv");
    fs::rename(f, moved);
    fs::remove(core::record_path(f.string()));
    std::ofstream(core::record_path(moved.string())) << "safepath unit record v1\ncommit 0123abc\ndirty false\nsettings "
                                                   << old_key << "\n";
  }
  const Output r = check();
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_EQ(lines(r.out), 2) << r.out;
  const std::regex line(".*/units/kernel_rmse/b_se_seed1_[0-9a-f]+(_timing)?\\.[0-9a-f]{12}\\.csv: stale: settings differ "
                        "from HEAD's: v0 -> v[0-9]+");
  std::istringstream in(r.out);
  for (std::string l; std::getline(in, l);) EXPECT_TRUE(std::regex_match(l, line)) << l;
}

TEST_F(UnitCheck, AUnitSavedBeforeRecordsIsStaleWithItsHashNamed) {
  for (const auto& f : unit_files(units_)) {
    fs::remove(core::record_path(f.string()));
    const std::string name = f.filename().string();
    fs::rename(f, f.parent_path() / (name.substr(0, name.size() - 16) + "000000000000.csv"));
  }
  const Output r = check();
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.out.find(".000000000000.csv: stale: saved under settings 000000000000 with no record"), std::string::npos)
      << r.out;
}

TEST_F(UnitCheck, AMissingUnitIsFlagged) {
  const fs::path gone = unit_files(units_).front();
  fs::remove(gone);
  const Output r = check();
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.out, units_ + "/" + gone.filename().string() + ": missing: no unit " +
                       gone.filename().string().substr(0, gone.filename().string().size() - 17) +
                       " under any settings, so its results have nothing behind them\n");
}

TEST_F(UnitCheck, AManifestStandsInForAnAbsentUnitsFolder) {
  // As in a committed reports folder: the units are not there, the manifest
  // that recorded them is.
  const Output m = run("manifest", "--out " + out_ + "/manifest.json --scenarios b", dir_);
  ASSERT_EQ(m.exit_code, 0) << m.err;
  fs::rename(units_, dir_.file("units_elsewhere"));
  Output r = check("--units-record " + out_ + "/manifest.json ");
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.err.find("records it): 2 unit files, 0 stale, 0 missing"), std::string::npos) << r.err;
  r = check("--eval-every 2 --units-record " + out_ + "/manifest.json ");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(lines(r.out), 2) << r.out;
  EXPECT_NE(r.out.find("records it): settings differ from HEAD's: eval_every=1 -> 2"), std::string::npos) << r.out;
  // Without the record, nothing stands behind the results.
  r = check();
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.out.find(": missing: "), std::string::npos) << r.out;
}

TEST(UnitCheckFlags, CheckGoesAloneAndTheRecordNeedsIt) {
  TempDir dir;
  Output r = run("kernel_rmse", "--check-units --merge", dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--check-units"), std::string::npos) << r.err;
  r = run("path_study", "--units-record x.json", dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--units-record: without --check-units"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace safepath
