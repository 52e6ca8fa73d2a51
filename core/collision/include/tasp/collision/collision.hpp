#pragma once
// core/collision: collision checking with named contact pairs. FCL stays
// behind this interface (no FCL type in this header).
//
// What is checked. A query has *active* bodies: by default every robot that
// is not articulated furniture, and every object attached to one; more
// objects can be made active (e.g. an object being placed). Checked pairs:
//   - links of one active robot against each other (self-collision), except
//     links welded by fixed joints, links joined by one joint, and pairs in
//     the robot's allowed-collision matrix;
//   - active bodies against each other and against the environment (all
//     other objects and furniture links, through an FCL dynamic AABB tree).
// Environment bodies are not checked against each other. An attached object
// is not checked against the link holding it nor that link's descendants
// (the hand and fingers grasping it), like MoveIt's touch links.
//
// A query can also make furniture links active (`movingFurniture`: a door
// swinging, a drawer sliding) and name *contact bodies* whose pairs with the
// robots are not checked (`contactObjects`, `contactRobots`: what a hand
// closes on, the furniture a playback skill manipulates). These implement the
// collision semantics of docs/tasp-plan.md ("Collision semantics").
//
// Thread safety: a CollisionWorld is immutable after construction; all
// member functions are const and may be called from any number of threads
// at once. Each call borrows a private FCL context from an internal pool.

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "tasp/common/budget.hpp"
#include "tasp/common/progress.hpp"
#include "tasp/scene/scene.hpp"

namespace tasp::collision {

// One side of a contact: a link of a robot (or furniture), or an object.
struct BodyId {
  enum class Kind { RobotLink, Object };
  Kind kind = Kind::Object;
  int index = -1;  // robot or object index in the scene
  int link = -1;   // link index for RobotLink
  friend bool operator==(const BodyId&, const BodyId&) = default;
};

struct Contact {
  BodyId first, second;
  std::string firstName, secondName;  // "spot/arm_link_wr1", "b1"
  double penetration = 0;             // depth when requested, else 0
};

struct CollisionQuery {
  bool allContacts = false;         // false: stop at the first colliding pair
  bool reportContacts = true;       // false: only CollisionReport::collision is set
  bool computePenetration = false;  // fill Contact::penetration (slower)
  std::size_t maxContacts = 64;
  bool selfCollision = true;
  std::vector<int> extraActiveObjects;  // objects checked against everything
  std::vector<int> ignoredObjects;      // left out of the query entirely
  std::vector<int> ignoredRobots;       // robots/furniture left out entirely
  bool ignoreMovableObjects = false;    // leave every movable, unattached object out
  // Motion of a few joints from a configuration already checked in full (an
  // arm moving on a standing robot): only the links these variables of
  // `movingRobot` move (and what they hold) are checked against the
  // environment and the rest of the robot; pairs of links that do not move
  // are skipped, since they are as they were when checked. -1: check all.
  // checkMotion and the motion planners set this themselves after checking
  // the start in full; a caller setting it must have done the same.
  int movingRobot = -1;
  std::vector<int> movingVariables;
  // Furniture whose joints move in this state (rule 3 of the collision
  // semantics): the links these variables of furniture `robot` move (the
  // child links of the joints they drive, mimic followers included, and all
  // their descendants), and the objects attached to those links, become
  // active: checked against every body that is not part of that furniture
  // (objects, other furniture, robots); the furniture's own other links are
  // exempt as the same body. Objects attached to a furniture link are active
  // in every query (rule 2) and keep their checks against the furniture's
  // links other than the holding link and its descendants. With
  // `movingRobot` set, the furniture values must be those of the state the
  // start was checked in, like everything else that does not move.
  struct MovingFurniture {
    int robot = -1;
    std::vector<int> variables;
  };
  std::vector<MovingFurniture> movingFurniture;
  // Contact bodies (object / robot-or-furniture indices): the pairs between
  // a robot that is not furniture (its links and the objects attached to it)
  // and these bodies are not checked; every other pair of theirs is (a door
  // a playback skill moves is still checked against a box in its way, a
  // grasped object against the table). Unlike `ignoredObjects` and
  // `ignoredRobots`, which leave bodies out entirely (failure explanation's
  // counterfactual worlds), contact bodies stay in the world.
  std::vector<int> contactObjects;
  std::vector<int> contactRobots;
};

struct CollisionReport {
  bool collision = false;
  std::vector<Contact> contacts;               // unique body pairs, at most maxContacts
  [[nodiscard]] std::string describe() const;  // "a vs b, c vs d"
};

struct DistanceReport {
  double distance = 0;  // negative or zero when in collision
  Contact closest;      // the pair that is closest
  bool valid = false;   // false when there is nothing to measure against
};

// Densely interpolated motion checking: a straight line in configuration
// space is checked at states spaced so that no variable moves more than
// `resolution` (radians or metres) between two checked states; both ends
// are checked.
struct MotionCheckResult {
  bool valid = true;
  std::size_t segment = 0;            // first failing segment (waypoint i to i+1)
  double fraction = 0;                // where on it, 0..1
  std::vector<double> configuration;  // the colliding configuration
  CollisionReport report;
};

// What a downward probe met first (CollisionWorld::probeDown).
struct ProbeHit {
  BodyId body;
  std::string name;  // "f1", "c1/drawer_top"
  double gap = 0;    // metres from the probe's start to the body
};

class CollisionWorld {
 public:
  // How pairs are tested. Exact: every pair whose bounding boxes meet is
  // tested on the real geometry. Proxy: a pair with a mesh is first tested
  // on conservative proxies (each mesh's convex hull grown by 0.1 mm,
  // convex_hull.hpp; primitives stand for themselves), and on the real
  // geometry only when the proxies meet. The proxies enclose the meshes, so
  // both modes give the same answers (collision, contact pairs, their
  // order); Proxy is faster where meshes come close without touching.
  // Distances are always measured on the real geometry.
  enum class Geometry { Proxy, Exact };
  struct Options {
    double defaultResolution = 0.02;  // rad or m, see MotionCheckResult
    Geometry geometry = Geometry::Proxy;
  };
  explicit CollisionWorld(std::shared_ptr<const scene::Scene> scene);
  CollisionWorld(std::shared_ptr<const scene::Scene> scene, Options options);
  ~CollisionWorld();
  CollisionWorld(const CollisionWorld&) = delete;
  CollisionWorld& operator=(const CollisionWorld&) = delete;

  [[nodiscard]] const scene::Scene& scene() const;
  [[nodiscard]] const Options& options() const;

  [[nodiscard]] CollisionReport check(const scene::SceneState& state,
                                      const CollisionQuery& query = {}) const;
  [[nodiscard]] bool inCollision(const scene::SceneState& state,
                                 const CollisionQuery& query = {}) const {
    return check(state, query).collision;
  }
  // Closest active-vs-environment pair (self pairs included when enabled).
  [[nodiscard]] DistanceReport distance(const scene::SceneState& state,
                                        const CollisionQuery& query = {}) const;

  // Moves `robot` through the variable-space waypoints of `variables` (the
  // other variables stay as in `state`), checking as documented above.
  [[nodiscard]] MotionCheckResult checkMotion(const scene::SceneState& state, int robot,
                                              std::span<const int> variables,
                                              const std::vector<std::vector<double>>& waypoints,
                                              const CollisionQuery& query = {},
                                              double resolution = 0) const;

  // checkMotion(...).valid, the same states checked with the same queries,
  // when only the answer is wanted: the first waypoint first (in full, as
  // checkMotion does), then the other waypoints, then each segment's
  // interior states in bisection order (bisection_order.hpp), so a motion
  // through an obstacle fails early. Where it fails is not reported: the
  // first failing state is checkMotion's.
  [[nodiscard]] bool motionValid(const scene::SceneState& state, int robot,
                                 std::span<const int> variables,
                                 const std::vector<std::vector<double>>& waypoints,
                                 const CollisionQuery& query = {}, double resolution = 0) const;

  // Rasterises the environment bodies of a query (objects and furniture that
  // are not active or ignored) into a 2-D grid: a cell is occupied when a
  // body intersects the box over that cell between heights zMin and zMax.
  // For each occupied cell, `owner` gives the body (index into `bodies`).
  struct GridSpec {
    double originX = 0, originY = 0, resolution = 0.05;
    int width = 0, height = 0;
    double zMin = 0, zMax = 2;
  };
  struct Raster {
    std::vector<std::uint8_t> occupied;  // width * height, row 0 = smallest y
    std::vector<int> owner;              // -1 or index into bodies
    std::vector<BodyId> bodies;
  };
  [[nodiscard]] Raster rasterizeEnvironment(const scene::SceneState& state,
                                            const CollisionQuery& query,
                                            const GridSpec& grid) const;
  // World-space axis-aligned bounds of everything in the scene (all robots
  // at this state, all objects); min > max when the scene is empty.
  void sceneBounds(const scene::SceneState& state, scene::Vec3& min, scene::Vec3& max) const;
  // Tight world-space axis-aligned bounds of one body's collision geometry
  // (an object, or one link of a robot or furniture) in this state: exact for
  // boxes, cylinders and spheres, the transformed vertices for meshes.
  // min > max when the body has no geometry or does not exist.
  void bodyBounds(const scene::SceneState& state, const BodyId& body, scene::Vec3& min,
                  scene::Vec3& max) const;

  // Rule 5 of the collision semantics (static pairs, checked once at load):
  // every movable object that is not attached, every furniture link a joint
  // moves and every object attached to furniture against every other body;
  // robots as in a default query. Fixed bodies are not checked against each
  // other (walls meeting at a corner). Every contact is reported.
  [[nodiscard]] CollisionReport checkStatic(const scene::SceneState& state) const;

  // The first body below a point: a vertical probe from `from` downwards
  // meets an object or a furniture link (never a link of a robot that is not
  // furniture; objects and robots in query.ignoredObjects / ignoredRobots are
  // skipped) within `maxDrop` metres. `gap` is how far the probe travels
  // before it meets the body, to 0.1 mm (0 when the point is inside it).
  // nullopt when nothing lies below within maxDrop. The probe is a square
  // prism 0.2 mm wide (docs/tasp-plan.md, "Supported placements").
  [[nodiscard]] std::optional<ProbeHit> probeDown(const scene::SceneState& state, scene::Vec3 from,
                                                  double maxDrop,
                                                  const CollisionQuery& query = {}) const;

  // Element count (one per collision geometry), for tools and benchmarks.
  [[nodiscard]] std::size_t elementCount() const;
  // Self-collision pairs of a robot that remain after the static rules.
  [[nodiscard]] std::size_t selfPairCount(int robot) const;

  // Display name of a body: "robot/link" or "object".
  [[nodiscard]] std::string bodyName(const BodyId& body) const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

// MoveIt-style allowed-collision matrix for one robot: pairs that are
// adjacent (one joint apart), in collision in the default configuration,
// always in collision, or never in collision over `samples` random
// configurations (seeded). Uses only the robot's own links.
struct AcmOptions {
  std::size_t samples = 2000;
  std::uint64_t seed = 1;
  double alwaysFraction = 0.95;  // in collision in at least this share: "always"
};
scene::AllowedCollisions computeAllowedCollisions(const scene::Scene& scene, int robot,
                                                  const AcmOptions& options = {});
// The same, stoppable and reporting: an "acm.progress" event (figures
// `samples` done and `of`) every few samples; nullopt when `budget` stops
// it first (the studio runs it on a worker thread with a Cancel button).
// A name of its own, not an overload, so that `&computeAllowedCollisions`
// stays one function.
std::optional<scene::AllowedCollisions> computeAllowedCollisionsWithBudget(
    const scene::Scene& scene, int robot, const AcmOptions& options, const Budget& budget,
    const ProgressSink& progress);

}  // namespace tasp::collision
