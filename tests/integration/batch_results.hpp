#pragma once
// What a batch output folder recorded, as the tests read it: the lines of
// OUT/results.jsonl as JSON and keyed by run id (batch_cli_test and
// slurm_cluster_test compare them; a half-written line throws).
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace tasp::test {

inline std::vector<nlohmann::json> batchResults(const std::filesystem::path& out) {
  std::vector<nlohmann::json> rs;
  std::ifstream in(out / "results.jsonl");
  std::string line;
  while (std::getline(in, line)) rs.push_back(nlohmann::json::parse(line));
  return rs;
}

inline std::map<std::string, nlohmann::json> byId(const std::vector<nlohmann::json>& rs) {
  std::map<std::string, nlohmann::json> m;
  for (const nlohmann::json& r : rs) m[r.at("id").get<std::string>()] = r;
  return m;
}

}  // namespace tasp::test
