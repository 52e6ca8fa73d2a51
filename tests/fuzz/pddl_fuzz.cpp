// libFuzzer target: the PDDL reader, builders and checker on arbitrary bytes.
// The input is split at the first NUL: before it a domain, after it a problem.
#include <cstddef>
#include <cstdint>
#include <string>

#include "tasp/pddl/load.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string all(reinterpret_cast<const char*>(data), size);
  const auto nul = all.find('\0');
  const std::string domain = all.substr(0, nul);
  const std::string problem = nul == std::string::npos ? std::string() : all.substr(nul + 1);
  auto t = tasp::pddl::loadTaskFromText(domain, "d.pddl", problem,
                                        nul == std::string::npos ? "" : "p.pddl");
  (void)t.diagnostics.formatAll();
  return 0;
}
