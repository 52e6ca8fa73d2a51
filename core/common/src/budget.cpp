#include "tasp/common/budget.hpp"

namespace tasp {

Budget Budget::seconds(double seconds, StopToken token) {
  Budget b;
  b.token_ = std::move(token);
  b.deadline_ = Clock::now() +
                std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
  return b;
}

Budget Budget::withToken(StopToken token) const {
  Budget b = *this;
  b.token_ = std::move(token);
  return b;
}

Budget Budget::capped(double seconds) const {
  Budget b = *this;
  const Clock::time_point limit = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                                     std::chrono::duration<double>(seconds));
  if (!b.deadline_ || limit < *b.deadline_) b.deadline_ = limit;
  return b;
}

StopReason Budget::exhausted() const {
  if (token_.stopRequested()) return StopReason::Cancelled;
  if (deadline_ && Clock::now() >= *deadline_) return StopReason::TimeLimit;
  return StopReason::None;
}

std::optional<double> Budget::remainingSeconds() const {
  if (!deadline_) return std::nullopt;
  return std::chrono::duration<double>(*deadline_ - Clock::now()).count();
}

}  // namespace tasp
