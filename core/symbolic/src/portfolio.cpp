// A portfolio: several complete engines stepped in turn, each for its slice
// of steps, all on the same task and bound, until one finds a plan or one
// runs out of states (a proof: every part is complete, for a bound too). The
// turns are counted in steps, not seconds, so a run is the same on every
// machine and under any load (TASP's runs are reproducible by seed).
//
// Each part keeps its own state registry: the parts see the task
// differently (greedy on FF and landmarks, width-based on novelty), and what
// one has explored tells the other nothing it can use. Memory is the sum.

#include "engine.hpp"

namespace tasp::symbolic::detail {

namespace {

class Portfolio final : public Engine {
 public:
  Portfolio(const Task& task, const PortfolioConfig& cfg, std::optional<Cost> bound) {
    for (const PortfolioPart& p : cfg.parts) {
      parts_.push_back({p.make(task, bound), p.slice, p.label});
    }
  }

  Step step() override {
    Part& p = parts_[current_];
    const Step r = p.engine->step();
    if (r == Step::Solved) {
      plan = p.engine->plan;
      solvedBy_ = current_;
      return Step::Solved;
    }
    // Every part is complete: one that runs out of states is a proof.
    if (r == Step::Exhausted) return Step::Exhausted;
    if (++used_ >= p.slice) {
      used_ = 0;
      current_ = (current_ + 1) % parts_.size();
    }
    return Step::Continue;
  }
  [[nodiscard]] Cost bestH() const override { return parts_.front().engine->bestH(); }
  [[nodiscard]] std::string heuristic() const override {
    // One word (the CLI's summary line is space-separated key=value).
    std::string s;
    for (const Part& p : parts_) s += (s.empty() ? "" : "|") + p.label;
    if (solvedBy_ < parts_.size()) s += ";plan-from=" + parts_[solvedBy_].label;
    return s;
  }
  [[nodiscard]] SearchStats statistics() const override {
    SearchStats s;
    for (const Part& p : parts_) addStats(s, p.engine->statistics());
    return s;
  }

 private:
  struct Part {
    std::unique_ptr<Engine> engine;
    std::uint64_t slice;
    std::string label;
  };
  std::vector<Part> parts_;
  std::size_t current_ = 0;
  std::uint64_t used_ = 0;
  std::size_t solvedBy_ = static_cast<std::size_t>(-1);
};

}  // namespace

std::unique_ptr<Engine> makePortfolio(const Task& task, const PortfolioConfig& cfg,
                                      std::optional<Cost> bound) {
  return std::make_unique<Portfolio>(task, cfg, bound);
}

}  // namespace tasp::symbolic::detail
