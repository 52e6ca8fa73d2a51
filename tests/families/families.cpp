#include "families.hpp"

#include <algorithm>
#include <random>
#include <set>
#include <utility>

namespace tasp::testing::families {

namespace {

// Deterministic across standard libraries: the engine is specified by the
// standard, the range reduction is ours.
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : g_(seed * 0x9e3779b97f4a7c15ULL + 17) {}
  std::size_t below(std::size_t n) { return n == 0 ? 0 : static_cast<std::size_t>(g_() % n); }
  bool chance(unsigned percent) { return below(100) < percent; }
  template <class T>
  void shuffle(std::vector<T>& v) {
    for (std::size_t i = v.size(); i > 1; --i) std::swap(v[i - 1], v[below(i)]);
  }

 private:
  std::mt19937_64 g_;
};

std::string name(const std::string& prefix, std::size_t i) { return prefix + std::to_string(i); }

std::string objects(const std::string& prefix, std::size_t n, const std::string& type) {
  std::string s;
  for (std::size_t i = 0; i < n; ++i) s += (s.empty() ? "" : " ") + name(prefix, i);
  return s + " - " + type;
}

Instance start(const std::string& family, int size, std::uint64_t seed) {
  Instance in;
  in.family = family;
  in.size = size;
  in.seed = seed;
  in.name = family + "-s" + std::to_string(size) + "-" + std::to_string(seed);
  return in;
}

// A connected undirected graph on n nodes: a random spanning tree plus
// `extra` random edges, as sorted pairs without duplicates.
std::set<std::pair<std::size_t, std::size_t>> randomGraph(Rng& rng, std::size_t n,
                                                          std::size_t extra) {
  std::set<std::pair<std::size_t, std::size_t>> edges;
  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = i;
  rng.shuffle(order);
  for (std::size_t i = 1; i < n; ++i) {
    const std::size_t a = order[i], b = order[rng.below(i)];
    edges.insert({std::min(a, b), std::max(a, b)});
  }
  for (std::size_t tries = 0; extra > 0 && tries < 20 * n; ++tries) {
    const std::size_t a = rng.below(n), b = rng.below(n);
    if (a == b) continue;
    if (edges.insert({std::min(a, b), std::max(a, b)}).second) --extra;
  }
  return edges;
}

// ---- courier ---------------------------------------------------------------

const char* kCourierDomain = R"((define (domain courier)
  (:requirements :typing :negative-preconditions :action-costs)
  (:types place truck parcel level)
  (:predicates (at ?t - truck ?p - place) (parcel-at ?c - parcel ?p - place)
               (in ?c - parcel ?t - truck) (loaded ?t - truck)
               (road ?a ?b - place) (station ?p - place)
               (fuel ?t - truck ?l - level) (next ?lower ?higher - level) (top ?l - level))
  (:functions (total-cost) - number (distance ?a ?b - place) - number)
  (:action drive
    :parameters (?t - truck ?a ?b - place ?have ?left - level)
    :precondition (and (at ?t ?a) (road ?a ?b) (fuel ?t ?have) (next ?left ?have))
    :effect (and (not (at ?t ?a)) (at ?t ?b) (not (fuel ?t ?have)) (fuel ?t ?left)
                 (increase (total-cost) (distance ?a ?b))))
  (:action refuel
    :parameters (?t - truck ?p - place ?have ?full - level)
    :precondition (and (at ?t ?p) (station ?p) (fuel ?t ?have) (top ?full) (not (top ?have)))
    :effect (and (not (fuel ?t ?have)) (fuel ?t ?full) (increase (total-cost) 3)))
  (:action load
    :parameters (?c - parcel ?t - truck ?p - place)
    :precondition (and (at ?t ?p) (parcel-at ?c ?p) (not (loaded ?t)))
    :effect (and (not (parcel-at ?c ?p)) (in ?c ?t) (loaded ?t) (increase (total-cost) 1)))
  (:action unload
    :parameters (?c - parcel ?t - truck ?p - place)
    :precondition (and (at ?t ?p) (in ?c ?t))
    :effect (and (not (in ?c ?t)) (parcel-at ?c ?p) (not (loaded ?t))
                 (increase (total-cost) 1)))))";

// Solvable: stations dominate the graph (every place is one or next to
// one) and a full tank holds 3 drives, so a truck can always reach any
// place: from a place with 1 unit left it goes to the adjacent station and
// back with 2, enough for one more road and a station after it.
Instance courier(int size, std::uint64_t seed) {
  Instance in = start("courier", size, seed);
  Rng rng(seed);
  const std::size_t k = 4 * static_cast<std::size_t>(size);
  const std::size_t places = 5 + 2 * k;
  const std::size_t trucks = 1 + k / 3;
  const std::size_t parcels = 2 + k;
  const auto edges = randomGraph(rng, places, places / 3);
  std::vector<std::vector<std::size_t>> adj(places);
  for (auto [a, b] : edges) {
    adj[a].push_back(b);
    adj[b].push_back(a);
  }
  std::vector<char> station(places, 0);
  std::vector<std::size_t> order(places);
  for (std::size_t i = 0; i < places; ++i) order[i] = i;
  rng.shuffle(order);
  for (std::size_t p : order) {
    bool covered = station[p] != 0;
    for (std::size_t q : adj[p]) covered = covered || station[q] != 0;
    if (!covered) station[p] = 1;
  }
  std::vector<std::size_t> stations;
  for (std::size_t p = 0; p < places; ++p)
    if (station[p]) stations.push_back(p);

  std::string init, goal;
  for (std::size_t l = 0; l + 1 < 4; ++l)
    init += " (next l" + std::to_string(l) + " l" + std::to_string(l + 1) + ")";
  init += " (top l3)";
  for (std::size_t p : stations) init += " (station " + name("p", p) + ")";
  for (auto [a, b] : edges) {
    const std::string d = std::to_string(1 + rng.below(9));
    for (auto [x, y] : {std::pair{a, b}, std::pair{b, a}}) {
      init += "\n    (road " + name("p", x) + " " + name("p", y) + ") (= (distance " +
              name("p", x) + " " + name("p", y) + ") " + d + ")";
    }
  }
  for (std::size_t t = 0; t < trucks; ++t) {
    init += "\n    (at " + name("t", t) + " " + name("p", stations[rng.below(stations.size())]) +
            ") (fuel " + name("t", t) + " l3)";
  }
  for (std::size_t c = 0; c < parcels; ++c) {
    const std::size_t from = rng.below(places);
    std::size_t to = rng.below(places - 1);
    if (to >= from) ++to;
    init += "\n    (parcel-at " + name("c", c) + " " + name("p", from) + ")";
    goal += " (parcel-at " + name("c", c) + " " + name("p", to) + ")";
  }
  in.domain = kCourierDomain;
  in.problem = "(define (problem " + in.name + ") (:domain courier)\n  (:objects " +
               objects("p", places, "place") + " " + objects("t", trucks, "truck") + " " +
               objects("c", parcels, "parcel") +
               " l0 l1 l2 l3 - level)\n  (:init (= (total-cost) 0)" + init + ")\n  (:goal (and" +
               goal + "))\n  (:metric minimize (total-cost)))\n";
  return in;
}

// ---- lights ----------------------------------------------------------------

const char* kLightsDomain = R"((define (domain lights)
  (:requirements :typing :negative-preconditions :conditional-effects :universal-preconditions)
  (:types cell)
  (:predicates (robot-at ?c - cell) (adjacent ?a ?b - cell) (touches ?a ?b - cell) (lit ?c - cell))
  (:action step
    :parameters (?a ?b - cell)
    :precondition (and (robot-at ?a) (adjacent ?a ?b))
    :effect (and (not (robot-at ?a)) (robot-at ?b)))
  (:action press
    :parameters (?c - cell)
    :precondition (robot-at ?c)
    :effect (forall (?d - cell)
              (and (when (and (touches ?c ?d) (lit ?d)) (not (lit ?d)))
                   (when (and (touches ?c ?d) (not (lit ?d))) (lit ?d)))))))";

// Solvable: the lights are what pressing `presses` distinct cells does to a
// dark board, and pressing the same cells again (in any order, walking
// between them) makes it dark.
Instance lights(int size, std::uint64_t seed) {
  Instance in = start("lights", size, seed);
  Rng rng(seed);
  static const int kRows[] = {4, 4, 5, 5, 6, 6, 7, 7};
  static const int kCols[] = {4, 5, 5, 6, 6, 7, 7, 8};
  static const int kPresses[] = {5, 6, 7, 8, 9, 10, 12, 13};
  const int i = std::clamp(size, 1, 8) - 1;
  const int rows = kRows[i], cols = kCols[i];
  const std::size_t cells = static_cast<std::size_t>(rows * cols);
  auto cell = [&](int r, int c) { return "x" + std::to_string(r) + "y" + std::to_string(c); };
  std::vector<char> lit;
  std::vector<std::size_t> order(cells);
  for (;;) {
    lit.assign(cells, 0);
    for (std::size_t k = 0; k < cells; ++k) order[k] = k;
    rng.shuffle(order);
    for (int k = 0; k < kPresses[i]; ++k) {
      const int r = static_cast<int>(order[static_cast<std::size_t>(k)]) / cols;
      const int c = static_cast<int>(order[static_cast<std::size_t>(k)]) % cols;
      for (auto [dr, dc] : {std::pair{0, 0}, {1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
        const int rr = r + dr, cc = c + dc;
        if (rr >= 0 && rr < rows && cc >= 0 && cc < cols)
          lit[static_cast<std::size_t>(rr * cols + cc)] ^= 1;
      }
    }
    if (std::count(lit.begin(), lit.end(), 1) > 0) break;  // presses that cancel: draw again
  }
  std::string objs, init;
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      objs += " " + cell(r, c);
      init += "\n    (touches " + cell(r, c) + " " + cell(r, c) + ")";
      for (auto [dr, dc] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
        const int rr = r + dr, cc = c + dc;
        if (rr < 0 || rr >= rows || cc < 0 || cc >= cols) continue;
        init += " (adjacent " + cell(r, c) + " " + cell(rr, cc) + ") (touches " + cell(r, c) + " " +
                cell(rr, cc) + ")";
      }
      if (lit[static_cast<std::size_t>(r * cols + c)]) init += " (lit " + cell(r, c) + ")";
    }
  }
  const std::size_t robot = rng.below(cells);
  init += "\n    (robot-at " +
          cell(static_cast<int>(robot) / cols, static_cast<int>(robot) % cols) + ")";
  in.domain = kLightsDomain;
  in.problem = "(define (problem " + in.name + ") (:domain lights)\n  (:objects" + objs +
               " - cell)\n  (:init" + init + ")\n  (:goal (forall (?c - cell) (not (lit ?c)))))\n";
  return in;
}

// ---- vault -----------------------------------------------------------------

const char* kVaultDomain = R"((define (domain vault)
  (:requirements :typing :negative-preconditions :disjunctive-preconditions
                 :existential-preconditions :universal-preconditions)
  (:types cell item gem colour - object key boots - item)
  (:predicates (at ?c - cell) (link ?a ?b - cell) (flooded ?c - cell) (locked ?c - cell)
               (door-colour ?c - cell ?col - colour) (key-colour ?k - key ?col - colour)
               (item-at ?i - item ?c - cell) (holding ?i - item)
               (gem-at ?g - gem ?c - cell) (has ?g - gem) (stored ?g - gem) (vault ?c - cell))
  (:action move
    :parameters (?a ?b - cell)
    :precondition (and (at ?a) (link ?a ?b) (not (locked ?b))
                       (or (not (flooded ?b)) (exists (?w - boots) (holding ?w))))
    :effect (and (not (at ?a)) (at ?b)))
  (:action unlock
    :parameters (?a ?b - cell ?k - key ?col - colour)
    :precondition (and (at ?a) (link ?a ?b) (locked ?b) (holding ?k)
                       (key-colour ?k ?col) (door-colour ?b ?col))
    :effect (and (not (locked ?b)) (not (holding ?k))))
  (:action take
    :parameters (?i - item ?c - cell)
    :precondition (and (at ?c) (item-at ?i ?c) (forall (?j - item) (not (holding ?j))))
    :effect (and (not (item-at ?i ?c)) (holding ?i)))
  (:action drop
    :parameters (?i - item ?c - cell)
    :precondition (and (at ?c) (holding ?i))
    :effect (and (not (holding ?i)) (item-at ?i ?c)))
  (:action collect
    :parameters (?g - gem ?c - cell)
    :precondition (and (at ?c) (gem-at ?g ?c))
    :effect (and (not (gem-at ?g ?c)) (has ?g)))
  (:action store
    :parameters (?g - gem ?c - cell)
    :precondition (and (at ?c) (has ?g) (vault ?c))
    :effect (and (not (has ?g)) (stored ?g)))))";

// Rooms in a row, each a small maze; a locked door cell joins room i - 1 to
// room i, and the key for it (one per door, colours shared) lies on a dry
// cell of an earlier room. Flooded cells are dead-end pockets off a room's
// dry maze, some with gems; the boots lie in room 0 next to the vault.
// Solvable: fetch keys in order and open every door (all on dry paths),
// then take the boots, collect every gem and store them in the vault. The
// one hand makes it a puzzle: boots dropped in a pocket cannot be fetched
// again.
Instance vault(int size, std::uint64_t seed) {
  Instance in = start("vault", size, seed);
  Rng rng(seed);
  const std::size_t rooms = 2 + static_cast<std::size_t>(size);
  const std::size_t side = size % 2 == 1 ? 3 : 4;  // room mazes of side x side cells
  const std::size_t colours = std::min<std::size_t>(3, rooms - 1 > 0 ? rooms - 1 : 1);
  std::vector<std::string> cells;
  std::vector<std::pair<std::size_t, std::size_t>> links;
  std::vector<char> flooded;
  std::vector<std::size_t> roomOf;
  std::vector<std::vector<std::size_t>> dry(rooms);  // dry cells per room
  std::vector<std::size_t> pockets;
  std::vector<std::size_t> entrance(rooms), exitCell(rooms);
  for (std::size_t r = 0; r < rooms; ++r) {
    const std::size_t base = cells.size();
    const std::size_t n = side * side;
    for (std::size_t k = 0; k < n; ++k) {
      cells.push_back("r" + std::to_string(r) + "c" + std::to_string(k));
      roomOf.push_back(r);
      flooded.push_back(0);
    }
    // A maze: random spanning tree of the grid, by randomised depth-first search.
    std::vector<char> seen(n, 0);
    std::vector<std::vector<std::size_t>> tree(n);
    std::vector<std::size_t> stack{0};
    seen[0] = 1;
    while (!stack.empty()) {
      const std::size_t c = stack.back();
      std::vector<std::size_t> next;
      const std::size_t row = c / side, col = c % side;
      if (row > 0) next.push_back(c - side);
      if (row + 1 < side) next.push_back(c + side);
      if (col > 0) next.push_back(c - 1);
      if (col + 1 < side) next.push_back(c + 1);
      rng.shuffle(next);
      bool moved = false;
      for (std::size_t d : next) {
        if (seen[d]) continue;
        seen[d] = 1;
        tree[c].push_back(d);
        tree[d].push_back(c);
        links.push_back({base + c, base + d});
        stack.push_back(d);
        moved = true;
        break;
      }
      if (!moved) stack.pop_back();
    }
    entrance[r] = base;  // corner 0
    exitCell[r] = base + n - 1;
    // Flooded pockets: leaves of the maze other than the entrance and exit.
    for (std::size_t k = 1; k + 1 < n; ++k) {
      if (tree[k].size() == 1 && rng.chance(50)) {
        flooded[base + k] = 1;
        pockets.push_back(base + k);
      }
    }
    for (std::size_t k = 0; k < n; ++k)
      if (!flooded[base + k]) dry[r].push_back(base + k);
  }
  // Doors: a cell of its own between the exit of room r - 1 and the entrance of r.
  struct Door {
    std::size_t cell, colour;
  };
  std::vector<Door> doors;
  for (std::size_t r = 1; r < rooms; ++r) {
    const std::size_t d = cells.size();
    cells.push_back("door" + std::to_string(r));
    roomOf.push_back(r);
    flooded.push_back(0);
    links.push_back({exitCell[r - 1], d});
    links.push_back({d, entrance[r]});
    doors.push_back({d, rng.below(colours)});
  }
  std::string objs, init, goal;
  for (const auto& c : cells) objs += " " + c;
  objs += " - cell";
  for (auto [a, b] : links) {
    init +=
        "\n    (link " + cells[a] + " " + cells[b] + ") (link " + cells[b] + " " + cells[a] + ")";
  }
  for (std::size_t c = 0; c < cells.size(); ++c)
    if (flooded[c]) init += " (flooded " + cells[c] + ")";
  std::string keys;
  for (std::size_t i = 0; i < doors.size(); ++i) {
    const std::string col = "col" + std::to_string(doors[i].colour);
    init += "\n    (locked " + cells[doors[i].cell] + ") (door-colour " + cells[doors[i].cell] +
            " " + col + ")";
    const std::size_t room = rng.below(i + 1);  // door i joins rooms i and i + 1
    const std::size_t at = dry[room][rng.below(dry[room].size())];
    keys += " k" + std::to_string(i);
    init += " (key-colour k" + std::to_string(i) + " " + col + ") (item-at k" + std::to_string(i) +
            " " + cells[at] + ")";
  }
  const std::size_t vaultCell = entrance[0];
  init += "\n    (vault " + cells[vaultCell] + ") (at " + cells[vaultCell] + ")";
  init += " (item-at boots0 " + cells[dry[0][std::min<std::size_t>(1, dry[0].size() - 1)]] + ")";
  // Gems: in some pockets and on some dry cells, at least one per room.
  std::size_t gems = 0;
  auto gemAt = [&](std::size_t c) {
    const std::string g = "g" + std::to_string(gems++);
    init += " (gem-at " + g + " " + cells[c] + ")";
    goal += " (stored " + g + ")";
  };
  for (std::size_t p : pockets)
    if (rng.chance(60)) gemAt(p);
  for (std::size_t r = 0; r < rooms; ++r) gemAt(dry[r][rng.below(dry[r].size())]);
  std::string gemObjs;
  for (std::size_t g = 0; g < gems; ++g) gemObjs += " g" + std::to_string(g);
  std::string colourObjs;
  for (std::size_t c = 0; c < colours; ++c) colourObjs += " col" + std::to_string(c);
  in.domain = kVaultDomain;
  in.problem = "(define (problem " + in.name + ") (:domain vault)\n  (:objects" + objs +
               (keys.empty() ? "" : keys + " - key") + " boots0 - boots" + gemObjs + " - gem" +
               colourObjs + " - colour)\n  (:init" + init + ")\n  (:goal (and" + goal + ")))\n";
  return in;
}

// ---- pancakes --------------------------------------------------------------

const char* kPancakesDomain = R"((define (domain pancakes)
  (:requirements :typing :conditional-effects)
  (:types pancake position)
  (:predicates (at ?p - pancake ?i - position) (mirror ?k ?i ?j - position))
  (:action flip
    :parameters (?k - position)
    :effect (forall (?p - pancake ?i ?j - position)
              (when (and (at ?p ?i) (mirror ?k ?i ?j)) (and (not (at ?p ?i)) (at ?p ?j)))))))";

// Solvable: every permutation sorts by prefix reversals (at most 2n - 3).
// (mirror k i j): flipping the top k moves position i to k + 1 - i (i != j;
// the middle pancake of an odd prefix stays).
Instance pancakes(int size, std::uint64_t seed) {
  Instance in = start("pancakes", size, seed);
  Rng rng(seed);
  const std::size_t n = 6 + 2 * static_cast<std::size_t>(size);
  std::vector<std::size_t> stack(n);
  for (;;) {
    for (std::size_t i = 0; i < n; ++i) stack[i] = i;
    rng.shuffle(stack);
    bool sorted = true;
    for (std::size_t i = 0; i < n; ++i) sorted = sorted && stack[i] == i;
    if (!sorted) break;
  }
  std::string init, goal;
  for (std::size_t k = 2; k <= n; ++k) {
    init += "\n   ";
    for (std::size_t i = 1; i <= k; ++i) {
      const std::size_t j = k + 1 - i;
      if (i != j)
        init += " (mirror " + name("q", k) + " " + name("q", i) + " " + name("q", j) + ")";
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    init += " (at " + name("c", stack[i]) + " " + name("q", i + 1) + ")";
    goal += " (at " + name("c", i) + " " + name("q", i + 1) + ")";
  }
  std::string positions;
  for (std::size_t i = 1; i <= n; ++i) positions += " " + name("q", i);
  in.domain = kPancakesDomain;
  in.problem = "(define (problem " + in.name + ") (:domain pancakes)\n  (:objects " +
               objects("c", n, "pancake") + positions + " - position)\n  (:init" + init +
               ")\n  (:goal (and" + goal + ")))\n";
  return in;
}

}  // namespace

const std::vector<Family>& families() {
  static const std::vector<Family> all = {
      {"courier", "typing, action costs, negative preconditions", courier},
      {"lights", "conditional effects, forall, negated quantified goal", lights},
      {"vault", "disjunctive, existential, universal and negative preconditions", vault},
      {"pancakes", "conditional effects under forall", pancakes},
  };
  return all;
}

const Family* findFamily(const std::string& n) {
  for (const auto& f : families())
    if (f.name == n) return &f;
  return nullptr;
}

const char* toString(Split s) { return s == Split::Tuning ? "tuning" : "report"; }

std::vector<Instance> splitInstances(Split split) {
  std::vector<Instance> out;
  const int sizes = split == Split::Tuning ? kTuningSizes : kTuningSizes + 1;
  for (const auto& f : families()) {
    for (int size = 1; size <= sizes; ++size) {
      if (split == Split::Tuning) {
        for (std::uint64_t seed : kTuningSeeds) out.push_back(f.generate(size, seed));
      } else {
        for (std::uint64_t seed : kReportSeeds) out.push_back(f.generate(size, seed));
      }
    }
  }
  return out;
}

}  // namespace tasp::testing::families
