#pragma once
// Runs `tasp` as a user does: a shell command line, with stdout and stderr
// captured apart and the exit code returned.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace tasp::test {

namespace fs = std::filesystem;
inline const std::string kTasp = TASP_CLI;
inline const fs::path kData = TASP_TEST_DATA;

struct CliRun {
  int code = -1;
  std::string out, err;
};

inline std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline CliRun run(const std::string& args) {
  const fs::path dir = fs::temp_directory_path();
  const std::string tag = std::to_string(::getpid());
  const fs::path out = dir / ("tasp-cli-" + tag + ".out"), err = dir / ("tasp-cli-" + tag + ".err");
  const std::string cmd = kTasp + " " + args + " >" + out.string() + " 2>" + err.string();
  const int status = std::system(cmd.c_str());
  CliRun r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  fs::remove(out);
  fs::remove(err);
  return r;
}

}  // namespace tasp::test
