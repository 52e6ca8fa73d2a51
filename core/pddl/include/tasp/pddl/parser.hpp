#pragma once
// core/pddl parser: text -> AST, recovering from errors so one run reports as
// many located problems as it can. Syntax (parentheses, section shapes,
// unsupported constructs) is reported here; meaning (undefined names, arity,
// types, scoping) by checkDomain/checkProblem in checker.hpp.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "tasp/common/diagnostics.hpp"
#include "tasp/pddl/ast.hpp"

namespace tasp::pddl {

// Limits that keep hostile input (fuzzers, truncated or binary files) from
// exhausting the stack or producing megabytes of messages.
inline constexpr std::size_t kMaxNesting = 500;
inline constexpr std::size_t kMaxNameLength = 1000;
inline constexpr std::size_t kMaxErrorsPerFile = 100;

// Return a value whenever the top-level shape was recognised, even with
// errors; check `diags.hasErrors()`.
std::optional<Domain> parseDomain(std::string_view text, const std::string& file,
                                  Diagnostics& diags);
std::optional<Problem> parseProblem(std::string_view text, const std::string& file,
                                    Diagnostics& diags);

// The `:requirements` flags the parser accepts (lower case, with the
// colon); editors offer these and no others.
const std::vector<std::string>& supportedRequirements();

// Reads a whole file; on failure reports `file: error: cannot read ...`.
std::optional<std::string> readFile(const std::string& path, Diagnostics& diags);

}  // namespace tasp::pddl
