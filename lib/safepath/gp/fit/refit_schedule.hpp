#pragma once
// When to re-estimate hyperparameters during a survey. An interface so a
// benchmark can swap the policy; that of docs/design.md §4.3 is EveryFourthTurn.
#include <memory>
#include <string>

namespace safepath::gp {

class RefitSchedule {
 public:
  virtual ~RefitSchedule() = default;
  // True if the hyperparameters should be re-estimated after survey turn
  // `turn` (turn t = t legs done, t >= 1).
  virtual bool should_refit(int turn) const = 0;
  virtual std::string name() const = 0;
};

// After turn 1 and after every turn divisible by kTurns (1, 4, 8, 12, ...).
class EveryFourthTurn final : public RefitSchedule {
 public:
  static constexpr int kTurns = 4;  // the paper's schedule (docs/design.md §4.3)
  bool should_refit(int turn) const override { return turn == 1 || (turn > 0 && turn % kTurns == 0); }
  std::string name() const override { return "turn 1 and every 4th"; }
};

// Every turn (for benchmarks of the schedule itself).
class EveryTurn final : public RefitSchedule {
 public:
  bool should_refit(int turn) const override { return turn >= 1; }
  std::string name() const override { return "every turn"; }
};

// Never: the initial hyperparameters throughout.
class NeverRefit final : public RefitSchedule {
 public:
  bool should_refit(int) const override { return false; }
  std::string name() const override { return "never"; }
};

}  // namespace safepath::gp
