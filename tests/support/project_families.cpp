// See project_families.hpp.
#include "project_families.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <queue>
#include <random>
#include <sstream>
#include <stdexcept>

namespace tasp::testing {
namespace fs = std::filesystem;
namespace {

constexpr double kPi = 3.14159265358979323846;

std::string readText(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + p.string());
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void writeText(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + p.string());
}

std::string num(double v) {
  if (std::abs(v) < 1e-12) v = 0;
  std::ostringstream o;
  o.precision(10);
  o << v;
  return o.str();
}

// Replaces the one occurrence of `from`; throws when it is not there (the
// shipped project the family is made from changed).
void replaceOnce(std::string& text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  if (at == std::string::npos) throw std::runtime_error("family template: no `" + from + "`");
  text.replace(at, from.size(), to);
}

// A planar pose.
struct Pose2 {
  double x = 0, y = 0, yaw = 0;
  [[nodiscard]] Pose2 operator*(const Pose2& local) const {
    const double c = std::cos(yaw), s = std::sin(yaw);
    return {x + c * local.x - s * local.y, y + s * local.x + c * local.y, yaw + local.yaw};
  }
  [[nodiscard]] Pose2 inverseTimes(double px, double py) const {  // world point in this frame
    const double c = std::cos(yaw), s = std::sin(yaw), dx = px - x, dy = py - y;
    return {c * dx + s * dy, -s * dx + c * dy, 0};
  }
};

std::string box(const std::string& name, double x, double y, double z, double yaw, double sx,
                double sy, double sz) {
  return "  - {name: " + name + ", pose: {xyz: [" + num(x) + ", " + num(y) + ", " + num(z) +
         "], rpy: [0, 0, " + num(yaw) + "]}, box: [" + num(sx) + ", " + num(sy) + ", " + num(sz) +
         "]}\n";
}

// --------------------------------------------------------------- rooms
struct Room {
  int i = 0, j = 0;
};

// A wall between two rooms (or a room and the outside): from (x0, y0) to
// (x1, y1), axis-aligned.
struct Wall {
  double x0, y0, x1, y1;
  bool inner = true;
  int door = -1;  // index into doors, when the wall holds one (at its middle)
};

struct Door {
  std::string name;
  int roomA = -1, roomB = -1;  // the two rooms, A before B in the grid's order
  int swingInto = -1;          // A or B: the room its +x side (the swing) faces
  Pose2 frame;                 // the door frame's pose
};

}  // namespace

SpotRooms writeSpotRooms(const fs::path& dir, const SpotRoomsSpec& spec,
                         const fs::path& shippedProjects) {
  const int C = std::max(1, spec.columns), R = std::max(1, spec.rows);
  if (C * R < 2) throw std::runtime_error("spot-rooms needs at least two rooms");
  constexpr double L = 5.0;  // room size, metres
  std::mt19937_64 rng(spec.seed * 0x9E3779B97F4A7C15ULL + 0x5107);
  auto roomIndex = [&](int i, int j) { return j * C + i; };
  auto roomName = [&](int r) { return "r" + std::to_string(r % C) + "_" + std::to_string(r / C); };
  const int n = C * R;

  // Doors: a random spanning tree of the grid (every room reachable), and
  // some of the other walls between rooms.
  std::vector<std::pair<int, int>> adjacent;
  for (int j = 0; j < R; ++j)
    for (int i = 0; i < C; ++i) {
      if (i + 1 < C) adjacent.push_back({roomIndex(i, j), roomIndex(i + 1, j)});
      if (j + 1 < R) adjacent.push_back({roomIndex(i, j), roomIndex(i, j + 1)});
    }
  std::shuffle(adjacent.begin(), adjacent.end(), rng);
  std::vector<int> parent(static_cast<std::size_t>(n));
  for (int r = 0; r < n; ++r) parent[static_cast<std::size_t>(r)] = r;
  auto find = [&](int r) {
    while (parent[static_cast<std::size_t>(r)] != r) r = parent[static_cast<std::size_t>(r)];
    return r;
  };
  std::vector<Door> doors;
  std::uniform_real_distribution<double> unit(0, 1);
  for (const auto& [a, b] : adjacent) {
    const bool tree = find(a) != find(b);
    if (tree) parent[static_cast<std::size_t>(find(a))] = find(b);
    if (!tree && unit(rng) >= spec.extraDoors) continue;
    Door d;
    d.roomA = a;
    d.roomB = b;
    d.swingInto = unit(rng) < 0.5 ? a : b;
    doors.push_back(d);
  }
  std::sort(doors.begin(), doors.end(), [](const Door& x, const Door& y) {
    return std::pair(x.roomA, x.roomB) < std::pair(y.roomA, y.roomB);
  });
  for (std::size_t k = 0; k < doors.size(); ++k) doors[k].name = "d" + std::to_string(k + 1);

  // The goal room: farthest from the start (room 0) through the doors; the
  // entry door: the last door of a shortest way there.
  std::vector<int> depth(static_cast<std::size_t>(n), -1), via(static_cast<std::size_t>(n), -1);
  std::queue<int> q;
  depth[0] = 0;
  q.push(0);
  while (!q.empty()) {
    const int r = q.front();
    q.pop();
    for (std::size_t k = 0; k < doors.size(); ++k) {
      const int o = doors[k].roomA == r   ? doors[k].roomB
                    : doors[k].roomB == r ? doors[k].roomA
                                          : -1;
      if (o < 0 || depth[static_cast<std::size_t>(o)] >= 0) continue;
      depth[static_cast<std::size_t>(o)] = depth[static_cast<std::size_t>(r)] + 1;
      via[static_cast<std::size_t>(o)] = static_cast<int>(k);
      q.push(o);
    }
  }
  int goal = 1;
  for (int r = 1; r < n; ++r)
    if (depth[static_cast<std::size_t>(r)] > depth[static_cast<std::size_t>(goal)]) goal = r;
  Door& entry = doors[static_cast<std::size_t>(via[static_cast<std::size_t>(goal)])];
  // Spot opens a door by pushing it (its skill works from the side away
  // from the swing): every door swings away from the start, into the room
  // farther from it, so each can be opened on the way out; between rooms
  // as far from the start, either way.
  for (Door& d : doors) {
    const int da = depth[static_cast<std::size_t>(d.roomA)],
              db = depth[static_cast<std::size_t>(d.roomB)];
    if (da != db) d.swingInto = da > db ? d.roomA : d.roomB;
  }
  if (spec.boardBesideDoor) entry.swingInto = goal;

  // Door frames: in the middle of the wall between their rooms, +x into the
  // room they swing into.
  for (Door& d : doors) {
    const int ai = d.roomA % C, aj = d.roomA / C, bi = d.roomB % C;
    const bool alongX = bi != ai;  // rooms side by side along x: the wall runs along y
    if (alongX)
      d.frame = {(ai + 1) * L, (aj + 0.5) * L, d.swingInto == d.roomB ? 0.0 : kPi};
    else
      d.frame = {(ai + 0.5) * L, (aj + 1) * L, d.swingInto == d.roomB ? kPi / 2 : -kPi / 2};
  }

  // Walls: the outside ones just outside the rooms, inner ones centred on
  // the boundary; a wall with a door is two pieces beside a 1.2 m frame.
  std::vector<Wall> walls;
  for (int j = 0; j < R; ++j)
    for (int i = 0; i < C; ++i) {
      const int r = roomIndex(i, j);
      if (i + 1 < C) {
        Wall w{(i + 1) * L, j * L, (i + 1) * L, (j + 1) * L};
        for (std::size_t k = 0; k < doors.size(); ++k)
          if (doors[k].roomA == r && doors[k].roomB == roomIndex(i + 1, j))
            w.door = static_cast<int>(k);
        walls.push_back(w);
      }
      if (j + 1 < R) {
        Wall w{i * L, (j + 1) * L, (i + 1) * L, (j + 1) * L};
        for (std::size_t k = 0; k < doors.size(); ++k)
          if (doors[k].roomA == r && doors[k].roomB == roomIndex(i, j + 1))
            w.door = static_cast<int>(k);
        walls.push_back(w);
      }
    }
  const double W = C * L, H = R * L;
  walls.push_back({-0.05, -0.1, -0.05, H + 0.1, false});
  walls.push_back({W + 0.05, -0.1, W + 0.05, H + 0.1, false});
  walls.push_back({-0.1, -0.05, W + 0.1, -0.05, false});
  walls.push_back({-0.1, H + 0.05, W + 0.1, H + 0.05, false});

  std::ostringstream objects;
  int wallCount = 0;
  auto wallBox = [&](double x0, double y0, double x1, double y1) {
    const bool alongY = std::abs(x1 - x0) < 1e-9;
    const double len = alongY ? std::abs(y1 - y0) : std::abs(x1 - x0);
    if (len < 0.05) return;
    objects << box("wall" + std::to_string(++wallCount), (x0 + x1) / 2, (y0 + y1) / 2, 1.05, 0,
                   alongY ? 0.1 : len, alongY ? len : 0.1, 2.1);
  };
  for (const Wall& w : walls) {
    if (w.door < 0) {
      wallBox(w.x0, w.y0, w.x1, w.y1);
      continue;
    }
    const bool alongY = std::abs(w.x1 - w.x0) < 1e-9;
    if (alongY) {
      const double c = (w.y0 + w.y1) / 2;
      wallBox(w.x0, w.y0, w.x1, c - 0.6);
      wallBox(w.x0, c + 0.6, w.x1, w.y1);
    } else {
      const double c = (w.x0 + w.x1) / 2;
      wallBox(w.x0, w.y0, c - 0.6, w.y1);
      wallBox(c + 0.6, w.y0, w.x1, w.y1);
    }
  }

  // The board: beside the entry door's hinge on the side it swings into
  // (where the panel lies open wide), or in the middle of a wall of the
  // goal room that has no door.
  const int gi = goal % C, gj = goal / C;
  Pose2 board;
  if (spec.boardBesideDoor) {
    board = entry.frame * Pose2{0.06, -1.15, 0};
  } else {
    struct Side {
      double x, y, yaw;  // the wall's middle and the board's heading (into the room)
      bool inner;
      int neighbour;
    };
    std::vector<Side> sides{
        {gi * L, (gj + 0.5) * L, 0, gi > 0, gi > 0 ? roomIndex(gi - 1, gj) : -1},
        {(gi + 1) * L, (gj + 0.5) * L, kPi, gi + 1 < C, gi + 1 < C ? roomIndex(gi + 1, gj) : -1},
        {(gi + 0.5) * L, gj * L, kPi / 2, gj > 0, gj > 0 ? roomIndex(gi, gj - 1) : -1},
        {(gi + 0.5) * L, (gj + 1) * L, -kPi / 2, gj + 1 < R,
         gj + 1 < R ? roomIndex(gi, gj + 1) : -1},
    };
    std::vector<Side> free;
    for (const Side& s : sides) {
      bool hasDoor = false;
      for (const Door& d : doors)
        if ((d.roomA == goal && d.roomB == s.neighbour) ||
            (d.roomB == goal && d.roomA == s.neighbour))
          hasDoor = true;
      if (!hasDoor) free.push_back(s);
    }
    if (free.empty())
      throw std::runtime_error("spot-rooms: every wall of the goal room has a door");
    const Side s = free[static_cast<std::size_t>(rng() % free.size())];
    board = Pose2{s.x, s.y, s.yaw} * Pose2{s.inner ? 0.06 : 0.01, 0, 0};
  }
  objects << box("b1", board.x, board.y, 1.2, board.yaw, 0.02, 0.8, 0.6);

  // Which doors, open wide, lie in front of the board: it hangs on their
  // wall, on the side they swing into, beside the hinge.
  SpotRooms out;
  for (const Door& d : doors) {
    const Pose2 b = d.frame.inverseTimes(board.x, board.y);
    if (b.x > 0 && b.x < 0.2 && b.y < -0.6 && b.y > -1.7) out.doorsBlockingBoard.push_back(d.name);
  }

  // The filing cabinet in the goal room's corner farthest from the board
  // and the entry door, facing the room's middle along one axis.
  const double cxGoal = (gi + 0.5) * L, cyGoal = (gj + 0.5) * L;
  Pose2 best;
  double bestScore = -1;
  for (int sx : {-1, 1})
    for (int sy : {-1, 1}) {
      const double x = cxGoal + sx * (L / 2 - 0.6), y = cyGoal + sy * (L / 2 - 0.6);
      const double score = std::min(std::hypot(x - board.x, y - board.y),
                                    std::hypot(x - entry.frame.x, y - entry.frame.y));
      if (score > bestScore) {
        bestScore = score;
        best = {x, y, sx < 0 ? 0.0 : kPi};  // front (+x) towards the middle along x
      }
    }
  objects << box("f1", best.x, best.y, 0.36, best.yaw, 0.5, 0.5, 0.72);

  // The start room: dock, and the chest with the eraser in its top drawer
  // (or a table with the eraser on it).
  const Pose2 chest{0.75, L - 1.5, 0};
  const bool hasChest = !spec.eraserOnTable || spec.emptyChest;
  const Pose2 chestAt = spec.eraserOnTable ? Pose2{0.75, 0.8, 0} : chest;
  if (spec.eraserOnTable) {
    objects << box("t0", chest.x, chest.y, 0.36, 0, 0.5, 0.5, 0.72);
    objects << "  - name: e1\n    pose: {xyz: [" << num(chest.x + 0.1) << ", " << num(chest.y)
            << ", 0.752]}\n    box: [0.12, 0.05, 0.06]\n    movable: true\n";
  } else {
    objects << "  - name: e1\n    pose: {xyz: [" << num(chest.x + 0.016) << ", " << num(chest.y)
            << ", 0.369]}\n    box: [0.12, 0.05, 0.06]\n    movable: true\n"
            << "    attached_to: {robot: c1, link: drawer_top}\n";
  }

  const fs::path models = shippedProjects / "models";
  const fs::path spot = shippedProjects / "spot-erase-board";
  std::ostringstream scene;
  scene << "# spot-rooms family (tests/support/project_families.cpp): " << C << " x " << R
        << " rooms, seed " << spec.seed << ".\n"
        << "robots:\n"
        << "  - name: spot\n"
        << "    urdf: " << (models / "spot_arm" / "spot_arm.urdf").string() << "\n"
        << "    base: {xyz: [2.0, 1.2, 0.51]}\n"
        << "    mobile: true\n"
        << "    footprint_radius: 0.3\n"
        << "    initial: {fl_hy: 0.8, fl_kn: -1.6, fr_hy: 0.8, fr_kn: -1.6,\n"
        << "              hl_hy: 0.8, hl_kn: -1.6, hr_hy: 0.8, hr_kn: -1.6,\n"
        << "              arm_sh1: -3.1, arm_el0: 3.1}\n"
        << "    groups:\n"
        << "      base: {base: true}\n"
        << "      arm: {joints: [arm_sh0, arm_sh1, arm_el0, arm_el1, arm_wr0, arm_wr1]}\n"
        << "    end_effectors:\n"
        << "      gripper: {link: arm_link_wr1, group: arm, tip: {xyz: [0.19, 0, 0]}}\n"
        << "    allowed_collisions: " << (spot / "spot.acm.yaml").string() << "\n"
        << "articulated:\n";
  for (const Door& d : doors)
    scene << "  - name: " << d.name << "\n"
          << "    urdf: " << (models / "furniture" / "room_door" / "room_door.urdf").string()
          << "\n"
          << "    base: {xyz: [" << num(d.frame.x) << ", " << num(d.frame.y) << ", 0], rpy: [0, 0, "
          << num(d.frame.yaw) << "]}\n"
          << "    joints: {hinge: 0.0}\n";
  if (hasChest)
    scene << "  - name: c1\n"
          << "    urdf: "
          << (models / "furniture" / "drawer_cabinet" / "drawer_cabinet.urdf").string()
          << "\n    base: {xyz: [" << num(chestAt.x) << ", " << num(chestAt.y) << ", 0]}\n";
  scene << "objects:\n" << objects.str() << "locations:\n  dock: {xyz: [2.0, 1.2, 0]}\nregions:\n";
  for (int r = 0; r < n; ++r)
    scene << "  " << roomName(r) << ": {min: [" << num((r % C) * L) << ", " << num((r / C) * L)
          << ", 0], max: [" << num((r % C + 1) * L) << ", " << num((r / C + 1) * L) << ", 2.1]}\n";

  std::ostringstream problem;
  problem << "; spot-rooms family: " << C << " x " << R << " rooms, seed " << spec.seed << ".\n"
          << "(define (problem spot-rooms)\n  (:domain spot-erase)\n  (:objects dock - dock "
          << (spec.eraserOnTable ? "t0 - surface" : "c1 - chest")
          << (spec.eraserOnTable && hasChest ? " c1 - chest" : "");
  for (const Door& d : doors) problem << " " << d.name;
  problem << " - door f1 - surface b1 - board e1 - eraser";
  for (int r = 0; r < n; ++r) problem << " " << roomName(r);
  problem << " - room)\n  (:init (at dock) (robot-in r0_0) (hand-empty) (in-room dock r0_0)\n"
          << "         (in-room " << (spec.eraserOnTable ? "t0" : "c1") << " r0_0) "
          << (spec.eraserOnTable ? "(on e1 t0)" : "(in e1 c1)")
          << (spec.eraserOnTable && hasChest ? " (in-room c1 r0_0)" : "") << "\n";
  for (const Door& d : doors) {
    const std::string a = roomName(d.roomA), b = roomName(d.roomB);
    const std::string into = roomName(d.swingInto);
    const std::string from = d.swingInto == d.roomA ? b : a;
    problem << "         (in-room " << d.name << " " << a << ") (in-room " << d.name << " " << b
            << ") (connects " << d.name << " " << a << " " << b << ") (connects " << d.name << " "
            << b << " " << a << ") (opens-from " << d.name << " " << from << ") (closes-from "
            << d.name << " " << into << ")\n";
  }
  problem << "         (in-room f1 " << roomName(goal) << ") (in-room b1 " << roomName(goal)
          << "))\n  (:goal (erased b1)))\n";

  std::string project = readText(spot / "project.yaml");
  replaceOnce(project, "path_file: paths/open_drawer.yaml",
              "path_file: " + (spot / "paths" / "open_drawer.yaml").string());
  replaceOnce(project, "domain: domain.pddl", "domain: " + (spot / "domain.pddl").string());
  replaceOnce(project, "  max_replans: 10", "  max_replans: 30");
  replaceOnce(project, "  time_limit: 60", "  time_limit: 300");
  // Pick from a table stands like Pick from the chest; keep the envelope.
  fs::create_directories(dir);
  if (spec.opensDoorsHoldingThings) {
    std::string domain = readText(spot / "domain.pddl");
    replaceOnce(domain, "(opens-from ?d ?r) (hand-empty) (not (open ?d))",
                "(opens-from ?d ?r) (not (open ?d))");
    writeText(dir / "domain.pddl", domain);
    replaceOnce(project, "domain: " + (spot / "domain.pddl").string(), "domain: domain.pddl");
    replaceOnce(project,
                "      base: {relative_to: ?d, x: [-1.3, -1.0], y: [-0.2, 0.2], facing: true, "
                "yaw_tolerance: 0.2}\n      hand_empty: true\n",
                "      base: {relative_to: ?d, x: [-1.3, -1.0], y: [-0.2, 0.2], facing: true, "
                "yaw_tolerance: 0.2}\n");
  }
  writeText(dir / "project.yaml", "# spot-rooms family (generated).\n" + project);
  writeText(dir / "problem.pddl", problem.str());
  writeText(dir / "scene.yaml", scene.str());

  out.project = dir / "project.yaml";
  out.goalRoom = roomName(goal);
  out.entryDoor = entry.name;
  out.boardInEntrySwing = std::find(out.doorsBlockingBoard.begin(), out.doorsBlockingBoard.end(),
                                    entry.name) != out.doorsBlockingBoard.end();
  for (const Door& d : doors) out.doors.push_back(d.name);
  out.rooms = n;
  return out;
}

// -------------------------------------------------------------- tabletop

Tabletop writeTabletop(const fs::path& dir, const TabletopSpec& spec,
                       const fs::path& shippedProjects) {
  std::mt19937_64 rng(spec.seed * 0xBF58476D1CE4E5B9ULL + 0x7AB1E);
  std::uniform_real_distribution<double> ux(0.60, 0.70), uy(-0.2, 0.2);
  Tabletop out;
  out.targetX = ux(rng);
  out.targetY = uy(rng);
  // Two in a row need the target at the far side, so the nearer obstacle
  // stays where the side grasp can reach it (not over the robot's base).
  if (spec.obstacles == Obstacles::TwoInARow) out.targetX += 0.08;
  struct Item {
    std::string name;
    double x, y;
  };
  std::vector<Item> items{{"target", out.targetX, out.targetY}};
  switch (spec.obstacles) {
    case Obstacles::None: break;
    case Obstacles::OneInFront:
      items.push_back({"o1", out.targetX - 0.13, out.targetY});
      out.inFront = {"o1"};
      break;
    case Obstacles::TwoInARow:
      items.push_back({"o1", out.targetX - 0.11, out.targetY});
      items.push_back({"o2", out.targetX - 0.22, out.targetY});
      out.inFront = {"o1", "o2"};
      break;
    case Obstacles::OffToTheSide: {
      const double y = out.targetY + 0.3 <= 0.42 ? out.targetY + 0.3 : out.targetY - 0.3;
      items.push_back({"o1", out.targetX, y});
      out.aside = {"o1"};
      break;
    }
  }
  // Free spots near the robot's side of the table, clear of every item.
  std::vector<std::pair<double, double>> spots;
  for (const auto& s : std::vector<std::pair<double, double>>{
           {0.32, 0.40}, {0.32, -0.40}, {0.46, 0.40}, {0.46, -0.40}, {0.32, 0.0}})
    if (std::all_of(items.begin(), items.end(), [&](const Item& it) {
          return std::hypot(it.x - s.first, it.y - s.second) > 0.16;
        }))
      spots.push_back(s);

  const fs::path models = shippedProjects / "models";
  const fs::path base = shippedProjects / "obstacle-first";
  std::ostringstream scene;
  scene
      << "# tabletop family (tests/support/project_families.cpp), seed " << spec.seed << ".\n"
      << "robots:\n  - name: panda\n    urdf: " << (models / "franka_panda" / "panda.urdf").string()
      << "\n    base: {xyz: [0, 0, 0]}\n"
      << "    initial: {panda_joint1: 0, panda_joint2: -0.785, panda_joint3: 0, panda_joint4: "
         "-2.356,\n              panda_joint5: 0, panda_joint6: 1.571, panda_joint7: 0.785, "
         "panda_finger_joint1: 0.04}\n"
      << "    groups:\n      arm: {joints: [panda_joint1, panda_joint2, panda_joint3, "
         "panda_joint4,\n                     panda_joint5, panda_joint6, panda_joint7]}\n"
      << "    end_effectors:\n      hand: {link: panda_hand, group: arm, tip: {xyz: [0, 0, "
         "0.1034]}}\n"
      << "    allowed_collisions: " << (base / "panda.acm.yaml").string() << "\n"
      << "objects:\n  - name: table\n    pose: {xyz: [0.5, 0, -0.03]}\n    box: [0.6, 1.0, 0.05]\n";
  for (const Item& it : items)
    scene << "  - name: " << it.name << "\n    movable: true\n    pose: {xyz: [" << num(it.x)
          << ", " << num(it.y) << ", 0.097]}\n    box: ["
          << (it.name == "target" ? "0.05, 0.05" : "0.06, 0.06") << ", 0.2]\n";

  std::ostringstream problem;
  problem << "; tabletop family, seed " << spec.seed << ".\n(define (problem tabletop)\n"
          << "  (:domain obstacle-first)\n  (:objects";
  for (const Item& it : items) problem << " " << it.name;
  problem << " - item table - surface)\n  (:init (hand-empty)";
  for (const Item& it : items) problem << " (on " << it.name << " table)";
  problem << ")\n  (:goal (holding target)))\n";

  std::ostringstream project;
  project << "# tabletop family (generated).\n"
          << "domain: " << (base / "domain.pddl").string() << "\nproblem: problem.pddl\n"
          << "scene: scene.yaml\nrobot: panda\nobstruction_predicate: blocks\n"
          << "planner:\n  time_limit: 120\n  seed: 1\n  samples_per_action: 4\n  max_replans: 12\n"
          << "  task_planner: gbfs\n  motion_planner: rrtconnect\n  motion_time_limit: 2\n"
          << "  resolution: 0.02\n  failure_reasoning: true\nobjects:\n";
  for (const Item& it : items)
    project << "  " << it.name
            << ":\n    grasps:\n      - {xyz: [0, 0, 0.03], rpy: [0, 1.5708, 0]}\n"
               "      - {xyz: [0, 0, 0.05], rpy: [0, 1.5708, 0]}\n";
  project << "  table:\n    placements:\n";
  for (const auto& [x, y] : spots)
    project << "      - {xyz: [" << num(x - 0.5) << ", " << num(y) << ", 0.127]}\n";
  project << "skills:\n"
          << "  - name: Pick\n    action: pick\n    class: motion\n    parameters: [?i, ?s]\n"
          << "    initiation: {hand_empty: true}\n    termination: {attach: ?i}\n"
          << "    obstruction_target: ?i\n"
          << "  - name: Place\n    action: place\n    class: motion\n    parameters: [?i, ?s]\n"
          << "    initiation: {holding: ?i}\n    termination: {detach: ?i, place_on: ?s}\n";
  fs::create_directories(dir);
  writeText(dir / "project.yaml", project.str());
  writeText(dir / "problem.pddl", problem.str());
  writeText(dir / "scene.yaml", scene.str());
  out.project = dir / "project.yaml";
  return out;
}

}  // namespace tasp::testing
