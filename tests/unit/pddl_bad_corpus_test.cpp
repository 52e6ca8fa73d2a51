// The bad_* corpus: one file per diagnostic, each naming the expected
// location and message in its first line (`; expect: L:C: message`). A
// bad_problem_* file is a problem checked against ok_domain.pddl.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "tasp/pddl/load.hpp"
#include "tasp/pddl/parser.hpp"

namespace {

namespace fs = std::filesystem;
const fs::path kDir = fs::path(TASP_TEST_DATA) / "bad";

struct Expectation {
  std::uint32_t line = 0, col = 0;
  std::string message;
};

Expectation readExpectation(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::string first;
  std::getline(in, first);
  Expectation e;
  const std::string tag = "; expect: ";
  EXPECT_EQ(first.rfind(tag, 0), 0U) << file << " has no `; expect:` line";
  std::istringstream ss(first.substr(tag.size()));
  char colon = 0;
  ss >> e.line >> colon >> e.col >> colon;
  std::getline(ss >> std::ws, e.message);
  return e;
}

std::vector<fs::path> corpus() {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(kDir)) {
    if (entry.path().filename().string().rfind("bad_", 0) == 0) files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

class BadCorpus : public ::testing::TestWithParam<fs::path> {};

TEST_P(BadCorpus, ReportsTheExpectedDiagnosticAtItsLocation) {
  const fs::path file = GetParam();
  const Expectation want = readExpectation(file);
  const bool isProblem = file.filename().string().rfind("bad_problem_", 0) == 0;
  const tasp::pddl::LoadedTask t =
      isProblem ? tasp::pddl::loadTask((kDir / "ok_domain.pddl").string(), file.string())
                : tasp::pddl::loadTask(file.string(), "");
  ASSERT_TRUE(t.diagnostics.hasErrors()) << file;
  bool found = false;
  for (const auto& d : t.diagnostics.all()) {
    if (d.file == file.string() && d.range.begin.line == want.line &&
        d.range.begin.col == want.col && d.message.find(want.message) != std::string::npos) {
      found = true;
    }
  }
  EXPECT_TRUE(found) << "expected " << want.line << ":" << want.col << ": " << want.message
                     << "\ngot:\n"
                     << t.diagnostics.formatAll();
  // Every diagnostic is printable as file:line:col: error: ...
  for (const auto& d : t.diagnostics.all()) {
    EXPECT_EQ(d.format().rfind(file.string() + ":", 0), 0U) << d.format();
  }
}

std::string testName(const ::testing::TestParamInfo<fs::path>& info) {
  std::string n = info.param.stem().string();
  for (auto& c : n) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return n;
}

INSTANTIATE_TEST_SUITE_P(Pddl, BadCorpus, ::testing::ValuesIn(corpus()), testName);

TEST(BadCorpus, CoversEveryDiagnosticTheIssueNames) {
  // One file per named diagnostic must exist; removing one fails here.
  for (const char* name :
       {"bad_undefined_predicate", "bad_arity", "bad_unknown_type", "bad_unbound_variable",
        "bad_duplicate_action", "bad_unbalanced", "bad_problem_wrong_type", "bad_truncated",
        "bad_binary", "bad_durative", "bad_numeric_fluent", "bad_derived"}) {
    EXPECT_TRUE(fs::exists(kDir / (std::string(name) + ".pddl"))) << name;
  }
}

}  // namespace
