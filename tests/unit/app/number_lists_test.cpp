// The command line's number lists (app/cli.hpp, parse_command_line): every
// UINT list takes items and ranges, parsed one way for every driver, and a
// list is refused in one line when an item is empty, twice or out of range.
// A range that ends at the largest whole number ends (the CLI fuzzer found
// `--realisations 18446744073709551615` looping forever when the counter
// wrapped past it).
#include <gtest/gtest.h>

#include <cstdint>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "safepath/app/cli.hpp"

namespace safepath::app {
namespace {

using List = std::vector<std::uint64_t>;
constexpr std::uint64_t kTop = std::numeric_limits<std::uint64_t>::max();

struct Parsed {
  int status = 0;  // parse_command_line's: -1 parsed, else the exit status
  List seeds;
  std::vector<double> alphas;
  std::string error;
};

Parsed parse(const std::vector<std::string>& flags) {
  Parsed p;
  CLI::App app{"test"};
  app.add_option("--seeds", p.seeds, "seeds")->delimiter(',');
  app.add_option("--alphas", p.alphas, "alphas")->delimiter(',');
  std::vector<std::string> args{"prog"};
  args.insert(args.end(), flags.begin(), flags.end());
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  std::ostringstream err;
  std::streambuf* old = std::cerr.rdbuf(err.rdbuf());
  p.status = parse_command_line(app, static_cast<int>(argv.size()), argv.data());
  std::cerr.rdbuf(old);
  p.error = err.str();
  return p;
}

TEST(NumberLists, ItemsAndRangesExpandInOrder) {
  EXPECT_EQ(parse({"--seeds", "1-3,9"}).seeds, (List{1, 2, 3, 9}));
  EXPECT_EQ(parse({"--seeds=7"}).seeds, (List{7}));
  EXPECT_EQ(parse({"--seeds", "4-4"}).seeds, (List{4}));
  EXPECT_EQ(parse({"--seeds", "1-3,9"}).status, -1);
}

TEST(NumberLists, ARangeAtTheLargestWholeNumberEnds) {
  EXPECT_EQ(parse({"--seeds", std::to_string(kTop)}).seeds, (List{kTop}));
  EXPECT_EQ(parse({"--seeds", std::to_string(kTop - 2) + "-" + std::to_string(kTop)}).seeds,
            (List{kTop - 2, kTop - 1, kTop}));
}

TEST(NumberLists, RefuseBackwardsWideOverlappingAndEmptyInOneLine) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"5-2", "'5-2'"}, {"1-1001", "at most 1000 items"}, {"1-3,2", "'2' twice"}, {"1,,2", "without empty items"},
      {"-2", "no sign"}, {"1-x", "'1-x'"}};
  for (const auto& [value, says] : cases) {
    const Parsed p = parse({"--seeds", value});
    EXPECT_EQ(p.status, 2) << value;
    EXPECT_EQ(p.error.rfind("prog: error: --seeds", 0), 0u) << value << ": " << p.error;
    EXPECT_NE(p.error.find(says), std::string::npos) << value << ": " << p.error;
    EXPECT_EQ(p.error.find('\n'), p.error.size() - 1) << value << ": " << p.error;
  }
}

TEST(NumberLists, RealListsTakeNoRanges) {
  EXPECT_EQ(parse({"--alphas", "0,0.75"}).alphas, (std::vector<double>{0, 0.75}));
  EXPECT_EQ(parse({"--alphas", "0-2"}).status, 2);  // a range of reals means nothing
  EXPECT_EQ(parse({"--alphas", "1,1.0"}).status, 2);  // one alpha twice
}

}  // namespace
}  // namespace safepath::app
