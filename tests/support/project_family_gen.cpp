// Writes one member of a generated project family (project_families.hpp)
// into a folder, for looking at it, planning it by hand or in the studio:
//   project_family_gen spot-rooms DIR [--columns C] [--rows R] [--seed S]
//                      [--board-far] [--eraser-on-table]
//                      [--open-doors-holding] [--empty-chest]
//   project_family_gen tabletop DIR [--seed S] [--obstacles none|one|two|aside]
#include <cstdio>
#include <cstdlib>
#include <string>

#include "project_families.hpp"

int main(int argc, char** argv) {
  using namespace tasp::testing;
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s spot-rooms|tabletop DIR [options]\n", argv[0]);
    return 30;
  }
  const std::string family = argv[1];
  const std::filesystem::path dir = argv[2];
  SpotRoomsSpec rooms;
  TabletopSpec table;
  for (int i = 3; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "%s needs a value\n", a.c_str());
        std::exit(30);
      }
      return argv[++i];
    };
    if (a == "--columns")
      rooms.columns = std::stoi(value());
    else if (a == "--rows")
      rooms.rows = std::stoi(value());
    else if (a == "--seed")
      rooms.seed = table.seed = std::stoull(value());
    else if (a == "--board-far")
      rooms.boardBesideDoor = false;
    else if (a == "--eraser-on-table")
      rooms.eraserOnTable = true;
    else if (a == "--open-doors-holding")
      rooms.opensDoorsHoldingThings = true;
    else if (a == "--empty-chest")
      rooms.emptyChest = true;
    else if (a == "--obstacles") {
      const std::string v = value();
      table.obstacles = v == "none"    ? Obstacles::None
                        : v == "two"   ? Obstacles::TwoInARow
                        : v == "aside" ? Obstacles::OffToTheSide
                                       : Obstacles::OneInFront;
    } else {
      std::fprintf(stderr, "unknown option %s\n", a.c_str());
      return 30;
    }
  }
  try {
    if (family == "spot-rooms") {
      const SpotRooms r = writeSpotRooms(dir, rooms, TASP_PROJECTS);
      std::printf("%s: %d rooms, goal %s, entry door %s%s\n", r.project.c_str(), r.rooms,
                  r.goalRoom.c_str(), r.entryDoor.c_str(),
                  r.boardInEntrySwing ? " (lies in front of the board when open)" : "");
    } else if (family == "tabletop") {
      const Tabletop t = writeTabletop(dir, table, TASP_PROJECTS);
      std::printf("%s: target at (%.3f, %.3f), %zu in front, %zu aside\n", t.project.c_str(),
                  t.targetX, t.targetY, t.inFront.size(), t.aside.size());
    } else {
      std::fprintf(stderr, "unknown family %s\n", family.c_str());
      return 30;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 31;
  }
  return 0;
}
