// tasp-example-skill: the smallest useful external skill for the
// "tasp.skill/1" protocol (docs/skill-protocol.md).
//
// It reads one request on stdin and answers on stdout: success with the
// request's `nominal` end state (what the skill's termination envelope
// promises), or with the unchanged world when there is no nominal state.
// `--fail-rate P` makes it fail with probability P, drawn from the request's
// seed, so a planner's reaction to failures can be shown reproducibly.
//
// Exit status: 0 whenever a reply was written (failure replies included),
// 2 for a bad command line or a request it cannot read (reason on stderr).
#include <nlohmann/json.hpp>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <random>
#include <string>

namespace {

constexpr const char* kProtocol = "tasp.skill/1";

void usage(std::ostream& os) {
  os << "usage: tasp-example-skill [--fail-rate P]\n"
        "Reads a tasp.skill/1 request (JSON) on stdin, writes the reply on stdout:\n"
        "success with the request's nominal end state (or the unchanged state).\n"
        "  --fail-rate P  fail with probability P in [0, 1], drawn from the request's seed\n";
}

int bad(const std::string& why) {
  std::cerr << "tasp-example-skill: " << why << "\n";
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  double failRate = 0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      usage(std::cout);
      return 0;
    }
    if (a == "--fail-rate" && i + 1 < argc) {
      char* end = nullptr;
      failRate = std::strtod(argv[++i], &end);
      if (end == argv[i] || *end != '\0' || !(failRate >= 0 && failRate <= 1))
        return bad("--fail-rate needs a number in [0, 1], got '" + std::string(argv[i]) + "'");
      continue;
    }
    usage(std::cerr);
    return bad("unknown option '" + a + "'");
  }

  std::string text;
  char chunk[65536];
  for (std::size_t n; (n = std::fread(chunk, 1, sizeof chunk, stdin)) > 0;) text.append(chunk, n);
  if (std::ferror(stdin)) return bad("cannot read the request from stdin");
  nlohmann::ordered_json request;
  try {
    request = nlohmann::ordered_json::parse(text);
  } catch (const nlohmann::ordered_json::exception& e) {
    return bad(std::string("the request is not JSON: ") + e.what());
  }
  if (!request.is_object() || request.value("protocol", std::string()) != kProtocol)
    return bad(std::string("the request does not speak ") + kProtocol);
  if (!request.contains("state") || !request["state"].is_object())
    return bad("the request has no \"state\"");

  const std::string skill = request.value("skill", std::string("?"));
  std::uint64_t seed = 0;
  if (request.contains("seed") && request["seed"].is_number_unsigned())
    seed = request["seed"].get<std::uint64_t>();

  nlohmann::ordered_json reply = nlohmann::ordered_json::object();
  reply["protocol"] = kProtocol;
  // One draw from a generator seeded by the request: the same request always
  // gives the same outcome. (53 bits to [0, 1) by hand: the result does not
  // depend on the standard library's distribution implementation.)
  std::mt19937_64 rng(seed);
  const double u = static_cast<double>(rng() >> 11) * 0x1.0p-53;
  if (u < failRate) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "%s: simulated failure (draw %.3f < fail rate %.3f, seed %llu)",
                  skill.c_str(), u, failRate, static_cast<unsigned long long>(seed));
    reply["outcome"] = "failure";
    reply["message"] = buf;
    // No "state": the world is unchanged as far as this skill knows.
  } else {
    const bool nominal = request.contains("nominal") && request["nominal"].is_object();
    reply["outcome"] = "success";
    reply["message"] = skill + (nominal ? ": nominal effect applied" : ": nothing to change");
    reply["state"] = nominal ? request["nominal"] : request["state"];
  }
  std::cout << reply.dump() << "\n";
  std::cout.flush();
  return std::cout ? 0 : 2;
}
