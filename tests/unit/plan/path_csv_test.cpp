#include "safepath/plan/path_csv.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "safepath/core/atomic_file.hpp"
#include "safepath/core/error.hpp"
#include "support/temp_dir.hpp"

namespace safepath::plan {
namespace {

std::string tmp(const std::string& name) {
  // Per process, removed at its exit: ctest runs tests as parallel processes.
  return (safepath::testing::process_scratch_dir() / name).string();
}

TEST(PathCsv, RoundTripsExactly) {
  const Path p{{0.1, 0.2}, {1.0 / 3.0, 2e-17}, {255.999999999, 3}};
  write_path_csv(tmp("p.csv"), p);
  const Path q = read_path_csv(tmp("p.csv"));
  ASSERT_EQ(q.size(), p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_EQ(q[i].x, p[i].x);
    EXPECT_EQ(q[i].y, p[i].y);
  }
}

TEST(PathCsv, RejectsMalformedFiles) {
  const auto bad = [](const std::string& name, const std::string& text) {
    core::write_file_atomically(tmp(name), text);
    return tmp(name);
  };
  EXPECT_THROW(read_path_csv(bad("nocol.csv", "x_m,z_m\n1,2\n3,4\n")), core::InputError);
  EXPECT_THROW(read_path_csv(bad("text.csv", "x_m,y_m\n1,2\n3,abc\n")), core::InputError);
  EXPECT_THROW(read_path_csv(bad("nan.csv", "x_m,y_m\n1,2\nnan,4\n")), core::InputError);
  EXPECT_THROW(read_path_csv(bad("one.csv", "x_m,y_m\n1,2\n")), core::InputError);
  EXPECT_THROW(read_path_csv(tmp("does_not_exist.csv")), core::InputError);
  try {
    read_path_csv(bad("one.csv", "x_m,y_m\n1,2\n"));
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("one.csv"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace safepath::plan
