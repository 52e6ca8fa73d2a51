#pragma once
// Generated planning families of our own (not IPC domains), for tuning and
// reporting the task planner off the IPC set (issue 17). Each family is a
// PDDL domain plus a problem generator, deterministic for a (size, seed):
// the same pair gives the same text on every machine (std::mt19937_64 and
// our own range reduction, no std::*_distribution, whose output the
// standard leaves to the library). Every problem is solvable by
// construction (each generator says why); the unit test solves and
// validates the small ones.
//
//   courier  trucks with discrete fuel and refuelling stations carry parcels
//            one at a time on a weighted road graph (action costs, negative
//            preconditions; running dry away from a station is a dead end the
//            delete relaxation does not see)
//   lights   lights-out on a grid walked by a robot: pressing toggles a cell
//            and its neighbours (conditional effects under forall; a goal
//            that is a universally quantified negation)
//   vault    keys and doors: one hand for a key or the boots, locked doors
//            consume a key, flooded cells need the boots (disjunctive,
//            existential and universal preconditions, negative ones)
//   pancakes sort a stack by flipping its top k (forall/when moves every
//            pancake of the prefix at once)
//
// Sizes grow so that the largest take the planners seconds (at sizes
// about a quarter of these, every tuning problem was solved by gbfs in under
// 0.2 s and the planners could not be told apart).
//
// The split (splitInstances): the tuning set and the report set share the
// families and sizes but not a seed, and the report set has one size more
// than the tuning set reaches, so nothing reported was seen while tuning.

#include <cstdint>
#include <string>
#include <vector>

namespace tasp::testing::families {

struct Instance {
  std::string family;  // "courier"
  std::string name;    // "courier-s3-101"
  int size = 1;
  std::uint64_t seed = 1;
  std::string domain;   // PDDL text
  std::string problem;  // PDDL text
};

struct Family {
  std::string name;
  std::string features;  // PDDL requirements it exercises, for the tables
  Instance (*generate)(int size, std::uint64_t seed);
};

const std::vector<Family>& families();
const Family* findFamily(const std::string& name);

enum class Split { Tuning, Report };
const char* toString(Split s);

// Sizes 1..kTuningSizes with seeds kTuningSeeds, and 1..kTuningSizes + 1 with
// kReportSeeds.
inline constexpr int kTuningSizes = 6;
inline constexpr std::uint64_t kTuningSeeds[] = {1, 2};
inline constexpr std::uint64_t kReportSeeds[] = {101, 102};

std::vector<Instance> splitInstances(Split split);

}  // namespace tasp::testing::families
