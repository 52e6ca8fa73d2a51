#pragma once
// Private to core/collision: the state a CollisionWorld shares between its
// calls. Only .cpp files of this module include it (it names FCL types).
#include <fcl/geometry/collision_geometry.h>

#include <memory>
#include <mutex>
#include <shared_mutex>
#include <vector>

#include "tasp/collision/collision.hpp"

namespace tasp::collision {

struct Context;

// One collision geometry of one body.
struct Element {
  BodyId body;
  scene::Transform origin;  // in the link or object frame
  std::shared_ptr<fcl::CollisionGeometryd> geometry;
  // Geometry::Proxy: what a pair test tries first. A mesh's conservative
  // proxy (mesh_proxy.hpp); a primitive stands for itself. Null for meshes
  // without volume and in Geometry::Exact: such an element is only ever
  // tested exactly (so the proxy test is always convex against convex).
  std::shared_ptr<const fcl::CollisionGeometryd> proxy;
  bool meshProxy = false;  // `proxy` is a mesh's hull, not the primitive itself
};

struct CollisionWorld::Impl {
  Impl(std::shared_ptr<const scene::Scene> scene, Options options);
  ~Impl();

  const std::uint64_t id;  // process-wide, for per-thread context slots
  std::shared_ptr<const scene::Scene> scene;
  Options options;
  std::vector<Element> elements;
  std::vector<std::vector<int>> robotElements;              // per robot
  std::vector<std::vector<int>> objectElements;             // per object
  std::vector<std::vector<std::pair<int, int>>> selfPairs;  // per robot, element pairs
  std::vector<std::vector<std::vector<bool>>> descendants;  // per robot: [a][b] = b is under a

  [[nodiscard]] bool pairExempt(const void* frame, int a, int b) const;
  // Links of `robot` that move when `variables` change: the child links of
  // the joints they drive (mimic followers included) and their descendants.
  void movedLinks(int robot, const std::vector<int>& variables, std::vector<bool>& out) const;
  [[nodiscard]] std::string bodyName(const BodyId& b) const;

  // Marks each element active, environment or ignored for a query.
  void assignRoles(const scene::SceneState& state, const CollisionQuery& query, Context& ctx) const;
  void run(const scene::SceneState& state, const CollisionQuery& query, CollisionReport* report,
           DistanceReport* distance) const;

  // FCL's CollisionObject constructor recomputes the *shared* geometry's
  // local bounding box (zeroing its radius first), so building a context
  // while another thread queries the same geometry is a data race. New
  // contexts are built under the exclusive lock; every query holds the
  // shared lock while it uses a context.
  mutable std::shared_mutex geometryMutex;
  std::unique_ptr<Context> acquire() const;
  void release(std::unique_ptr<Context> context) const;
  mutable std::mutex poolMutex;
  mutable std::vector<std::unique_ptr<Context>> pool;
};

}  // namespace tasp::collision
