#pragma once
// Generated TASP projects for tests and tamp_bench: problem families a user
// could write from the docs, varied by a seed, each with the facts its
// geometry implies (known by construction), so tests assert properties
// instead of fixed action lists.
//
//   spot-rooms  Spot in a grid of rooms (not only a row) joined by doors
//               that swing into either room; the board hangs either where
//               the door into its room lies when open wide (so failure
//               reasoning must learn that this door blocks the board) or on
//               a far wall; the eraser in the chest's drawer or on a table;
//               doors opened with the hand empty or holding the eraser.
//   tabletop    a Franka Panda at a table: a target box anywhere across the
//               table, obstacles in front of it (none, one, two in a row
//               that only block together, or off to the side where they
//               block nothing), side grasps from the robot's side.
//
// Models come from the shipped projects/models (found at run time), so the
// generated folders hold only text files.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace tasp::testing {

// ------------------------------------------------------------ spot-rooms
struct SpotRoomsSpec {
  int columns = 2, rows = 1;    // rooms along x and along y (at least two rooms)
  std::uint64_t seed = 1;       // which walls get doors, their swing, where things stand
  bool boardBesideDoor = true;  // the board where the goal room's entry door lies open
  bool eraserOnTable = false;   // the eraser on a table in the start room, not in the drawer
  // Spot opens doors with the eraser in its hand (a push with the body):
  // the domain's and the envelope's hand-empty condition on open-door
  // dropped, so a plan may pick first, open the door and head for the
  // board from the door it stands at.
  bool opensDoorsHoldingThings = false;
  // With the eraser on a table: the chest stands in the start room all the
  // same, its drawer empty (furniture the routes pass).
  bool emptyChest = false;
  double extraDoors = 0.3;  // chance of a door in a wall the spanning tree left shut
};

struct SpotRooms {
  std::filesystem::path project;  // project.yaml
  std::string goalRoom;           // where the board hangs
  std::string entryDoor;          // the door the shortest way into the goal room passes
  // Whether the entry door, open wide, lies in front of the board (by
  // construction: the board hangs beside its hinge on the side it swings
  // into).
  bool boardInEntrySwing = false;
  std::vector<std::string> doors;  // every door
  // For each door, whether open wide it lies in front of the board.
  std::vector<std::string> doorsBlockingBoard;
  int rooms = 0;
};

SpotRooms writeSpotRooms(const std::filesystem::path& dir, const SpotRoomsSpec& spec,
                         const std::filesystem::path& shippedProjects);

// -------------------------------------------------------------- tabletop
enum class Obstacles {
  None,          // the target alone
  OneInFront,    // one obstacle between the robot and the target
  TwoInARow,     // two, one behind the other, between the robot and the target
  OffToTheSide,  // one, far to the side: in nobody's way
};

struct TabletopSpec {
  std::uint64_t seed = 1;  // where the target stands
  Obstacles obstacles = Obstacles::OneInFront;
};

struct Tabletop {
  std::filesystem::path project;
  std::vector<std::string> inFront;  // obstacles between the robot and the target
  std::vector<std::string> aside;    // obstacles that block nothing
  double targetX = 0, targetY = 0;
};

Tabletop writeTabletop(const std::filesystem::path& dir, const TabletopSpec& spec,
                       const std::filesystem::path& shippedProjects);

}  // namespace tasp::testing
