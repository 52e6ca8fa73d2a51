#pragma once
// core/common progress: core calls never print; they report events to a
// sink the caller supplies (the CLI prints them, the GUI queues them to its
// thread). A sink must be cheap and must not throw.

#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace tasp {

struct ProgressEvent {
  std::string kind;     // e.g. "search.progress", "search.plan-improved"
  std::string message;  // one human-readable line
  std::vector<std::pair<std::string, double>> figures;  // named numbers
};

using ProgressSink = std::function<void(const ProgressEvent&)>;

inline void report(const ProgressSink& sink, ProgressEvent event) {
  if (sink) sink(event);
}

}  // namespace tasp
