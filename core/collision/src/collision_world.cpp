// CollisionWorld: FCL behind our interface. Geometry is converted once
// (meshes become OBBRSS bounding-volume hierarchies, shared by every
// context); each concurrent call borrows a Context holding its own FCL
// collision objects and broadphase tree, so calls never share mutable state.
#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <map>
#include <mutex>
#include <set>

#include "collision_impl.hpp"
#include "mesh_proxy.hpp"
#include "tasp/collision/bisection_order.hpp"

namespace tasp::collision {

using scene::Transform;

namespace {

fcl::Transform3d toFcl(const Transform& t) {
  fcl::Transform3d f = fcl::Transform3d::Identity();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) f.linear()(r, c) = t.rotation(r, c);
  f.translation() = Eigen::Vector3d(t.translation.x, t.translation.y, t.translation.z);
  return f;
}

std::shared_ptr<fcl::CollisionGeometryd> makeGeometry(
    const scene::Shape& shape,
    std::map<std::pair<const scene::TriangleMesh*, std::array<double, 3>>,
             std::shared_ptr<fcl::CollisionGeometryd>>& meshCache) {
  if (const auto* b = std::get_if<scene::Box>(&shape))
    return std::make_shared<fcl::Boxd>(b->size.x, b->size.y, b->size.z);
  if (const auto* c = std::get_if<scene::Cylinder>(&shape))
    return std::make_shared<fcl::Cylinderd>(c->radius, c->length);
  if (const auto* s = std::get_if<scene::Sphere>(&shape))
    return std::make_shared<fcl::Sphered>(s->radius);
  const auto& m = std::get<scene::MeshShape>(shape);
  const auto key =
      std::make_pair(m.mesh.get(), std::array<double, 3>{m.scale.x, m.scale.y, m.scale.z});
  if (auto it = meshCache.find(key); it != meshCache.end()) return it->second;
  auto model = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
  std::vector<Eigen::Vector3d> points;
  points.reserve(m.mesh->vertices.size());
  for (const auto& v : m.mesh->vertices)
    points.emplace_back(v.x * m.scale.x, v.y * m.scale.y, v.z * m.scale.z);
  std::vector<fcl::Triangle> tris;
  tris.reserve(m.mesh->triangles.size());
  for (const auto& t : m.mesh->triangles) tris.emplace_back(t[0], t[1], t[2]);
  model->beginModel(static_cast<int>(tris.size()), static_cast<int>(points.size()));
  model->addSubModel(points, tris);
  model->endModel();
  model->computeLocalAABB();
  meshCache.emplace(key, model);
  return model;
}

}  // namespace

struct Context {
  std::vector<fcl::CollisionObjectd> objects;  // one per element
  fcl::DynamicAABBTreeCollisionManagerd environment;
  // What the environment tree was last updated for.
  std::uint64_t objectsVersion = 0;
  std::vector<std::uint64_t> robotVersions;
  bool built = false;
  std::vector<std::vector<Transform>> linkPoses;  // per robot, this query's FK
  // Per-query scratch, kept to avoid allocating on every check.
  std::vector<std::uint8_t> role;
  std::vector<int> activeElements;
  std::vector<std::pair<int, int>> holder;
  std::vector<bool> robotIgnored, objectIgnored, objectActive;
  std::vector<bool> linkMoves;  // per link of query.movingRobot
  // Furniture with links made active by query.movingFurniture (per robot),
  // and a scratch list of moved links.
  std::vector<bool> furnitureActive;
  std::vector<bool> furnitureLinks;
  // Contact bodies of this query (query.contactObjects / contactRobots).
  bool hasContacts = false;
  std::vector<bool> objectContact, robotContact;
  // What assignRoles() last computed, and for which query shape.
  bool rolesValid = false;
  std::uint64_t rolesObjectsVersion = 0;
  bool rolesIgnoreMovable = false;
  std::size_t activeBodies = 0;
};

namespace {
// Each thread keeps the context it used last, so a thread that checks one
// world over and over takes no lock for it. Worlds are told apart by a
// process-wide id (an address could be reused by a later world). A context
// left here by a world that is gone holds only its own FCL objects and
// shared geometry, and is dropped when the thread ends or another world
// takes the slot.
struct ThreadSlot {
  std::uint64_t world = 0;
  std::unique_ptr<Context> context;
};
thread_local ThreadSlot tSlot;

std::uint64_t nextWorldId() {
  static std::atomic<std::uint64_t> counter{0};
  return counter.fetch_add(1, std::memory_order_relaxed) + 1;
}
}  // namespace

CollisionWorld::Impl::~Impl() = default;

CollisionWorld::Impl::Impl(std::shared_ptr<const scene::Scene> sceneIn, Options opts)
    : id(nextWorldId()), scene(std::move(sceneIn)), options(opts) {
  std::map<std::pair<const scene::TriangleMesh*, std::array<double, 3>>,
           std::shared_ptr<fcl::CollisionGeometryd>>
      meshCache;
  auto setProxy = [&](Element& e, const scene::Shape& shape) {
    if (options.geometry != Geometry::Proxy) return;
    if (const auto* m = std::get_if<scene::MeshShape>(&shape)) {
      if (m->mesh) e.proxy = meshProxy(*m->mesh, m->scale);
      e.meshProxy = e.proxy != nullptr;
    } else {
      e.proxy = e.geometry;
    }
  };
  robotElements.resize(scene->robots.size());
  objectElements.resize(scene->objects.size());
  for (std::size_t r = 0; r < scene->robots.size(); ++r) {
    const auto& inst = scene->robots[r];
    const auto& links = inst.model->links();
    for (std::size_t l = 0; l < links.size(); ++l) {
      for (const auto& g : links[l].collisions) {
        Element e;
        e.body = {BodyId::Kind::RobotLink, static_cast<int>(r), static_cast<int>(l)};
        e.origin = g.origin;
        e.geometry = makeGeometry(g.shape, meshCache);
        setProxy(e, g.shape);
        const int idx = static_cast<int>(elements.size());
        elements.push_back(std::move(e));
        robotElements[r].push_back(idx);
      }
    }
    // Descendants of each link (for the touch-link rule of attachments).
    descendants.emplace_back(links.size(), std::vector<bool>(links.size(), false));
    auto& d = descendants.back();
    for (std::size_t l = links.size(); l-- > 0;) {
      d[l][l] = true;
      // links are topologically ordered: parents first, so walk up.
      int cur = static_cast<int>(l);
      while (links[static_cast<std::size_t>(cur)].parentJoint >= 0) {
        cur = inst.model
                  ->joints()[static_cast<std::size_t>(
                      links[static_cast<std::size_t>(cur)].parentJoint)]
                  .parentLink;
        d[static_cast<std::size_t>(cur)][l] = true;
      }
    }
  }
  for (std::size_t o = 0; o < scene->objects.size(); ++o) {
    for (const auto& g : scene->objects[o].geometry) {
      Element e;
      e.body = {BodyId::Kind::Object, static_cast<int>(o), -1};
      e.origin = g.origin;
      e.geometry = makeGeometry(g.shape, meshCache);
      setProxy(e, g.shape);
      objectElements[o].push_back(static_cast<int>(elements.size()));
      elements.push_back(std::move(e));
    }
  }
  selfPairs.resize(scene->robots.size());
  for (std::size_t r = 0; r < scene->robots.size(); ++r) {
    if (scene->robots[r].articulated) continue;
    const auto& elems = robotElements[r];
    for (std::size_t i = 0; i < elems.size(); ++i)
      for (std::size_t j = i + 1; j < elems.size(); ++j) {
        const int li = elements[static_cast<std::size_t>(elems[i])].body.link;
        const int lj = elements[static_cast<std::size_t>(elems[j])].body.link;
        if (scene->robots[r].model->linksAdjacent(li, lj)) continue;
        if (scene->robots[r].allowed.allowed(li, lj)) continue;
        selfPairs[r].push_back({elems[i], elems[j]});
      }
  }
}

std::string CollisionWorld::Impl::bodyName(const BodyId& b) const {
  if (b.kind == BodyId::Kind::Object) return scene->objects[static_cast<std::size_t>(b.index)].name;
  const auto& r = scene->robots[static_cast<std::size_t>(b.index)];
  return r.name + "/" + r.model->links()[static_cast<std::size_t>(b.link)].name;
}

std::unique_ptr<Context> CollisionWorld::Impl::acquire() const {
  if (tSlot.world == id && tSlot.context) return std::move(tSlot.context);
  {
    std::lock_guard lock(poolMutex);
    if (!pool.empty()) {
      auto c = std::move(pool.back());
      pool.pop_back();
      return c;
    }
  }
  auto c = std::make_unique<Context>();
  std::unique_lock exclusive(geometryMutex);
  c->objects.reserve(elements.size());
  for (std::size_t i = 0; i < elements.size(); ++i) {
    c->objects.emplace_back(elements[i].geometry);
    c->objects.back().setUserData(reinterpret_cast<void*>(i));
  }
  return c;
}

void CollisionWorld::Impl::release(std::unique_ptr<Context> c) const {
  if (!tSlot.context || tSlot.world == id) {
    tSlot.world = id;
    tSlot.context = std::move(c);
    return;
  }
  std::lock_guard lock(poolMutex);
  pool.push_back(std::move(c));
}

namespace {

// Which elements take part in this query, and how.
enum Role : std::uint8_t { Ignored, Environment, Active };

struct QueryFrame {
  const CollisionWorld::Impl* world = nullptr;
  const CollisionQuery* query = nullptr;
  Context* ctx = nullptr;
  std::vector<std::uint8_t>& role;   // Role per element
  std::vector<int>& activeElements;  // in a stable order
  // Attached objects: object index -> (robot, link) holding it.
  std::vector<std::pair<int, int>>& holder;
  CollisionReport* report = nullptr;
  std::set<std::pair<std::string, std::string>> seen;
  bool done = false;
  // distance mode
  bool distanceMode = false;
  DistanceReport* dist = nullptr;
};

}  // namespace

// Narrowphase on one element pair; records a contact. Returns true when the
// query can stop.
static bool testPair(QueryFrame& f, int a, int b);

bool CollisionWorld::Impl::pairExempt(const void* framePtr, int a, int b) const {
  const auto& f = *static_cast<const QueryFrame*>(framePtr);
  const Element& ea = elements[static_cast<std::size_t>(a)];
  const Element& eb = elements[static_cast<std::size_t>(b)];
  if (ea.body.kind == eb.body.kind && ea.body.index == eb.body.index) {
    // The same object, or the same robot (only its precomputed self pairs
    // are checked) or piece of furniture (its links among themselves).
    return true;
  }
  if (f.ctx->hasContacts) {
    // The robot (not furniture) a body belongs to or is held by, or -1.
    auto actor = [&](const Element& e) {
      if (e.body.kind == BodyId::Kind::RobotLink)
        return scene->robots[static_cast<std::size_t>(e.body.index)].articulated ? -1
                                                                                 : e.body.index;
      const int r = f.holder[static_cast<std::size_t>(e.body.index)].first;
      return r >= 0 && !scene->robots[static_cast<std::size_t>(r)].articulated ? r : -1;
    };
    auto contact = [&](const Element& e) {
      return e.body.kind == BodyId::Kind::Object
                 ? f.ctx->objectContact[static_cast<std::size_t>(e.body.index)]
                 : f.ctx->robotContact[static_cast<std::size_t>(e.body.index)];
    };
    if ((contact(ea) && actor(eb) >= 0) || (contact(eb) && actor(ea) >= 0)) return true;
  }
  // An attached object does not collide with the hand holding it.
  auto touches = [&](const Element& obj, const Element& link) {
    if (obj.body.kind != BodyId::Kind::Object || link.body.kind != BodyId::Kind::RobotLink)
      return false;
    const auto& h = f.holder[static_cast<std::size_t>(obj.body.index)];
    if (h.first != link.body.index) return false;
    return descendants[static_cast<std::size_t>(h.first)][static_cast<std::size_t>(h.second)]
                      [static_cast<std::size_t>(link.body.link)];
  };
  return touches(ea, eb) || touches(eb, ea);
}

static bool testPair(QueryFrame& f, int a, int b) {
  const auto& w = *f.world;
  auto& oa = f.ctx->objects[static_cast<std::size_t>(a)];
  auto& ob = f.ctx->objects[static_cast<std::size_t>(b)];
  const BodyId& ba = w.elements[static_cast<std::size_t>(a)].body;
  const BodyId& bb = w.elements[static_cast<std::size_t>(b)].body;
  if (f.distanceMode) {
    fcl::DistanceRequestd req;
    fcl::DistanceResultd res;
    fcl::distance(&oa, &ob, req, res);
    if (!f.dist->valid || res.min_distance < f.dist->distance) {
      f.dist->valid = true;
      f.dist->distance = res.min_distance;
      f.dist->closest = {ba, bb, w.bodyName(ba), w.bodyName(bb), 0};
    }
    return false;
  }
  const bool depth = f.query->computePenetration;
  const Element& ea = w.elements[static_cast<std::size_t>(a)];
  const Element& eb = w.elements[static_cast<std::size_t>(b)];
  if (ea.proxy && eb.proxy && (ea.meshProxy || eb.meshProxy)) {
    // The proxies enclose the geometry: when they are apart, so is the pair.
    fcl::CollisionRequestd proxyReq;
    fcl::CollisionResultd proxyRes;
    fcl::collide(ea.proxy.get(), oa.getTransform(), eb.proxy.get(), ob.getTransform(), proxyReq,
                 proxyRes);
    if (!proxyRes.isCollision()) return false;
  }
  fcl::CollisionRequestd req(1, depth);
  fcl::CollisionResultd res;
  fcl::collide(&oa, &ob, req, res);
  if (!res.isCollision()) return false;
  f.report->collision = true;
  if (!f.query->reportContacts) {
    f.done = true;
    return true;
  }
  std::string na = w.bodyName(ba), nb = w.bodyName(bb);
  double pen = depth && res.numContacts() > 0 ? res.getContact(0).penetration_depth : 0.0;
  if (f.seen.insert({na, nb}).second) {
    if (f.report->contacts.size() < f.query->maxContacts)
      f.report->contacts.push_back({ba, bb, std::move(na), std::move(nb), pen});
  } else if (depth) {
    for (auto& c : f.report->contacts)
      if (c.firstName == na && c.secondName == nb) c.penetration = std::max(c.penetration, pen);
  }
  if (!f.query->allContacts || f.report->contacts.size() >= f.query->maxContacts) f.done = true;
  return f.done;
}

namespace {

bool broadphaseCallback(fcl::CollisionObjectd* o1, fcl::CollisionObjectd* o2, void* data) {
  auto& f = *static_cast<QueryFrame*>(data);
  if (f.done) return true;
  const int a = static_cast<int>(reinterpret_cast<std::uintptr_t>(o1->getUserData()));
  const int b = static_cast<int>(reinterpret_cast<std::uintptr_t>(o2->getUserData()));
  // o1 is the queried active element; o2 comes from the environment tree.
  const int env = f.role[static_cast<std::size_t>(a)] == Active ? b : a;
  const int act = env == b ? a : b;
  if (f.role[static_cast<std::size_t>(env)] != Environment) return false;
  if (f.world->pairExempt(&f, act, env)) return false;
  return testPair(f, act, env);
}

bool distanceCallback(fcl::CollisionObjectd* o1, fcl::CollisionObjectd* o2, void* data,
                      double& dist) {
  auto& f = *static_cast<QueryFrame*>(data);
  const int a = static_cast<int>(reinterpret_cast<std::uintptr_t>(o1->getUserData()));
  const int b = static_cast<int>(reinterpret_cast<std::uintptr_t>(o2->getUserData()));
  const int env = f.role[static_cast<std::size_t>(a)] == Active ? b : a;
  const int act = env == b ? a : b;
  if (f.role[static_cast<std::size_t>(env)] == Environment && !f.world->pairExempt(&f, act, env))
    testPair(f, act, env);
  dist = f.dist->valid ? f.dist->distance : dist;
  return false;
}

bool aabbOverlap(const fcl::CollisionObjectd& a, const fcl::CollisionObjectd& b) {
  return a.getAABB().overlap(b.getAABB());
}

}  // namespace

void CollisionWorld::Impl::assignRoles(const scene::SceneState& state, const CollisionQuery& query,
                                       Context& ctx) const {
  const auto& sc = *scene;
  const std::size_t nRobots = sc.robots.size();
  const std::size_t nObjects = sc.objects.size();
  auto& robotIgnored = ctx.robotIgnored;
  auto& objectIgnored = ctx.objectIgnored;
  auto& objectActive = ctx.objectActive;
  robotIgnored.assign(nRobots, false);
  objectIgnored.assign(nObjects, false);
  for (int r : query.ignoredRobots)
    if (r >= 0 && static_cast<std::size_t>(r) < nRobots)
      robotIgnored[static_cast<std::size_t>(r)] = true;
  for (int o : query.ignoredObjects)
    if (o >= 0 && static_cast<std::size_t>(o) < nObjects)
      objectIgnored[static_cast<std::size_t>(o)] = true;
  ctx.holder.assign(nObjects, {-1, -1});
  objectActive.assign(nObjects, false);
  for (std::size_t o = 0; o < nObjects; ++o) {
    if (const auto& at = state.attachment(static_cast<int>(o))) {
      // A held object goes wherever its robot goes: active with it, or
      // left out with it.
      ctx.holder[o] = {at->robot, at->link};
      if (robotIgnored[static_cast<std::size_t>(at->robot)])
        objectIgnored[o] = true;
      else
        objectActive[o] = true;
    } else if (query.ignoreMovableObjects && sc.objects[o].movable) {
      objectIgnored[o] = true;
    }
  }
  for (int o : query.extraActiveObjects)
    if (o >= 0 && static_cast<std::size_t>(o) < nObjects)
      objectActive[static_cast<std::size_t>(o)] = true;

  ctx.role.assign(elements.size(), Ignored);
  for (std::size_t r = 0; r < nRobots; ++r) {
    if (robotIgnored[r]) continue;
    const Role role = sc.robots[r].articulated ? Environment : Active;
    for (int e : robotElements[r]) ctx.role[static_cast<std::size_t>(e)] = role;
  }
  // Moving furniture: the links its moving joints carry are active.
  ctx.furnitureActive.assign(nRobots, false);
  for (const auto& m : query.movingFurniture) {
    if (m.robot < 0 || static_cast<std::size_t>(m.robot) >= nRobots) continue;
    const auto r = static_cast<std::size_t>(m.robot);
    if (robotIgnored[r] || !sc.robots[r].articulated) continue;
    movedLinks(m.robot, m.variables, ctx.furnitureLinks);
    for (int e : robotElements[r])
      if (ctx.furnitureLinks[static_cast<std::size_t>(
              elements[static_cast<std::size_t>(e)].body.link)]) {
        ctx.role[static_cast<std::size_t>(e)] = Active;
        ctx.furnitureActive[r] = true;
      }
  }
  for (std::size_t o = 0; o < nObjects; ++o) {
    if (objectIgnored[o]) continue;
    for (int e : objectElements[o])
      ctx.role[static_cast<std::size_t>(e)] = objectActive[o] ? Active : Environment;
  }

  std::size_t activeBodies = 0;
  for (std::size_t r = 0; r < nRobots; ++r)
    if (!robotIgnored[r] && !sc.robots[r].articulated && !robotElements[r].empty()) ++activeBodies;
  for (std::size_t o = 0; o < nObjects; ++o)
    if (objectActive[o] && !objectIgnored[o] && !objectElements[o].empty()) ++activeBodies;
  for (std::size_t r = 0; r < nRobots; ++r)
    if (ctx.furnitureActive[r]) ++activeBodies;

  ctx.activeBodies = activeBodies;
}

void CollisionWorld::Impl::movedLinks(int robot, const std::vector<int>& variables,
                                      std::vector<bool>& out) const {
  const auto& model = *scene->robots[static_cast<std::size_t>(robot)].model;
  const auto& joints = model.joints();
  const auto& below = descendants[static_cast<std::size_t>(robot)];
  out.assign(model.links().size(), false);
  auto driven = [&](int variable) {
    return variable >= 0 &&
           std::find(variables.begin(), variables.end(), variable) != variables.end();
  };
  for (const scene::Joint& j : joints) {
    const bool moves =
        driven(j.variable) ||
        (j.mimicLeader >= 0 && driven(joints[static_cast<std::size_t>(j.mimicLeader)].variable));
    if (!moves || j.childLink < 0) continue;
    const auto& sub = below[static_cast<std::size_t>(j.childLink)];
    for (std::size_t l = 0; l < sub.size(); ++l)
      if (sub[l]) out[l] = true;
  }
}

void CollisionWorld::Impl::run(const scene::SceneState& state, const CollisionQuery& query,
                               CollisionReport* report, DistanceReport* dist) const {
  auto ctxOwner = acquire();
  Context& ctx = *ctxOwner;
  std::shared_lock shared(geometryMutex);
  QueryFrame f{
      .role = ctx.role, .activeElements = ctx.activeElements, .holder = ctx.holder, .seen = {}};
  f.world = this;
  f.query = &query;
  f.ctx = &ctx;
  f.report = report;
  f.dist = dist;
  f.distanceMode = dist != nullptr;
  CollisionReport scratch;
  if (!f.report) f.report = &scratch;

  const auto& sc = *scene;
  const std::size_t nRobots = sc.robots.size();
  const std::size_t nObjects = sc.objects.size();
  auto& robotIgnored = ctx.robotIgnored;
  auto& objectIgnored = ctx.objectIgnored;
  auto& objectActive = ctx.objectActive;
  // Who is active, environment or ignored depends on the query's lists and
  // on the attachments only; a plain query on an unchanged object table (a
  // planner checking configurations) reuses the last answer.
  // (Contact bodies do not change roles: they are looked up per pair.)
  const bool plainQuery = query.ignoredObjects.empty() && query.ignoredRobots.empty() &&
                          query.extraActiveObjects.empty() && query.movingFurniture.empty();
  if (!(plainQuery && ctx.rolesValid && ctx.rolesObjectsVersion == state.objectsVersion() &&
        ctx.rolesIgnoreMovable == query.ignoreMovableObjects)) {
    assignRoles(state, query, ctx);
    ctx.rolesValid = plainQuery;
    ctx.rolesObjectsVersion = state.objectsVersion();
    ctx.rolesIgnoreMovable = query.ignoreMovableObjects;
  }
  f.activeElements.clear();
  const std::size_t activeBodies = ctx.activeBodies;
  ctx.hasContacts = !query.contactObjects.empty() || !query.contactRobots.empty();
  if (ctx.hasContacts) {
    ctx.objectContact.assign(nObjects, false);
    ctx.robotContact.assign(nRobots, false);
    for (int o : query.contactObjects)
      if (o >= 0 && static_cast<std::size_t>(o) < nObjects)
        ctx.objectContact[static_cast<std::size_t>(o)] = true;
    for (int r : query.contactRobots)
      if (r >= 0 && static_cast<std::size_t>(r) < nRobots)
        ctx.robotContact[static_cast<std::size_t>(r)] = true;
  }

  // Links that move in this query (all of them unless the query says).
  const int movingRobot =
      query.movingRobot >= 0 && static_cast<std::size_t>(query.movingRobot) < nRobots &&
              !sc.robots[static_cast<std::size_t>(query.movingRobot)].articulated
          ? query.movingRobot
          : -1;
  auto& linkMoves = ctx.linkMoves;
  if (movingRobot >= 0) movedLinks(movingRobot, query.movingVariables, linkMoves);
  auto elementMoves = [&](int e) {
    const Element& el = elements[static_cast<std::size_t>(e)];
    return el.body.kind != BodyId::Kind::RobotLink || el.body.index != movingRobot ||
           linkMoves[static_cast<std::size_t>(el.body.link)];
  };

  // Poses of active elements: always fresh.
  ctx.linkPoses.resize(nRobots);
  for (std::size_t r = 0; r < nRobots; ++r) {
    if (robotIgnored[r] || sc.robots[r].articulated) continue;
    auto& poses = ctx.linkPoses[r];
    state.linkPoses(static_cast<int>(r), poses);
    for (int e : robotElements[r]) {
      const Element& el = elements[static_cast<std::size_t>(e)];
      auto& obj = ctx.objects[static_cast<std::size_t>(e)];
      obj.setTransform(toFcl(poses[static_cast<std::size_t>(el.body.link)] * el.origin));
      obj.computeAABB();
      if (movingRobot < 0 || elementMoves(e)) f.activeElements.push_back(e);
    }
  }
  for (std::size_t o = 0; o < nObjects; ++o) {
    if (!objectActive[o] || objectIgnored[o]) continue;
    // A held object's pose comes from its link's pose computed just above
    // (SceneState::objectPose would run the robot's FK again).
    const auto& at = state.attachment(static_cast<int>(o));
    const Transform pose = at && !sc.robots[static_cast<std::size_t>(at->robot)].articulated
                               ? ctx.linkPoses[static_cast<std::size_t>(at->robot)]
                                              [static_cast<std::size_t>(at->link)] *
                                     at->linkToObject
                               : state.objectPose(static_cast<int>(o));
    for (int e : objectElements[o]) {
      auto& obj = ctx.objects[static_cast<std::size_t>(e)];
      obj.setTransform(toFcl(pose * elements[static_cast<std::size_t>(e)].origin));
      obj.computeAABB();
      f.activeElements.push_back(e);
    }
  }

  // Furniture links a moving joint carries (their poses are set with the
  // environment's below).
  for (std::size_t r = 0; r < nRobots; ++r) {
    if (!ctx.furnitureActive[r]) continue;
    for (int e : robotElements[r])
      if (ctx.role[static_cast<std::size_t>(e)] == Active) f.activeElements.push_back(e);
  }

  // The environment tree holds every object and furniture element; it is
  // refreshed only when their poses may have changed.
  bool stale = !ctx.built || ctx.objectsVersion != state.objectsVersion();
  ctx.robotVersions.resize(nRobots, 0);
  for (std::size_t r = 0; r < nRobots && !stale; ++r)
    if (sc.robots[r].articulated && ctx.robotVersions[r] != state.robotVersion(static_cast<int>(r)))
      stale = true;
  if (stale) {
    for (std::size_t o = 0; o < nObjects; ++o) {
      if (state.attachment(static_cast<int>(o))) continue;  // moves with its robot
      const Transform pose = state.objectPose(static_cast<int>(o));
      for (int e : objectElements[o]) {
        auto& obj = ctx.objects[static_cast<std::size_t>(e)];
        obj.setTransform(toFcl(pose * elements[static_cast<std::size_t>(e)].origin));
        obj.computeAABB();
      }
    }
    for (std::size_t r = 0; r < nRobots; ++r) {
      if (!sc.robots[r].articulated) continue;
      auto& poses = ctx.linkPoses[r];
      state.linkPoses(static_cast<int>(r), poses);
      for (int e : robotElements[r]) {
        const Element& el = elements[static_cast<std::size_t>(e)];
        auto& obj = ctx.objects[static_cast<std::size_t>(e)];
        obj.setTransform(toFcl(poses[static_cast<std::size_t>(el.body.link)] * el.origin));
        obj.computeAABB();
      }
      ctx.robotVersions[r] = state.robotVersion(static_cast<int>(r));
    }
    if (!ctx.built) {
      std::vector<fcl::CollisionObjectd*> env;
      for (std::size_t r = 0; r < nRobots; ++r)
        if (sc.robots[r].articulated)
          for (int e : robotElements[r]) env.push_back(&ctx.objects[static_cast<std::size_t>(e)]);
      for (std::size_t o = 0; o < nObjects; ++o)
        for (int e : objectElements[o]) env.push_back(&ctx.objects[static_cast<std::size_t>(e)]);
      ctx.environment.registerObjects(env);
      ctx.environment.setup();
      ctx.built = true;
    } else {
      ctx.environment.update();
    }
    ctx.objectsVersion = state.objectsVersion();
  }

  // 1. Self-collision of active robots.
  if (query.selfCollision) {
    for (std::size_t r = 0; r < nRobots && !f.done; ++r) {
      if (robotIgnored[r] || sc.robots[r].articulated) continue;
      const bool restricted = static_cast<int>(r) == movingRobot;
      for (const auto& [a, b] : selfPairs[r]) {
        if (restricted && !elementMoves(a) && !elementMoves(b)) continue;
        if (!f.distanceMode && !aabbOverlap(ctx.objects[static_cast<std::size_t>(a)],
                                            ctx.objects[static_cast<std::size_t>(b)]))
          continue;
        if (testPair(f, a, b)) break;
      }
    }
  }
  // 2. Active bodies against each other (different bodies only; nothing
  //    to do when only one body is active).
  for (std::size_t i = 0; activeBodies > 1 && i < f.activeElements.size() && !f.done; ++i)
    for (std::size_t j = i + 1; j < f.activeElements.size() && !f.done; ++j) {
      const int a = f.activeElements[i], b = f.activeElements[j];
      if (pairExempt(&f, a, b)) continue;
      if (!f.distanceMode && !aabbOverlap(ctx.objects[static_cast<std::size_t>(a)],
                                          ctx.objects[static_cast<std::size_t>(b)]))
        continue;
      testPair(f, a, b);
    }
  // 2b. With a restricted query, what the moving links hold against the
  //     robot's links that do not move (a knife in one hand against the
  //     other hand): neither side is in the lists above.
  if (movingRobot >= 0) {
    const auto& still = robotElements[static_cast<std::size_t>(movingRobot)];
    for (std::size_t i = 0; i < f.activeElements.size() && !f.done; ++i) {
      const int a = f.activeElements[i];
      const Element& ea = elements[static_cast<std::size_t>(a)];
      if (ea.body.kind != BodyId::Kind::Object) continue;
      const auto& h = ctx.holder[static_cast<std::size_t>(ea.body.index)];
      if (h.first != movingRobot || !linkMoves[static_cast<std::size_t>(h.second)]) continue;
      for (std::size_t j = 0; j < still.size() && !f.done; ++j) {
        const int b = still[j];
        if (elementMoves(b) || ctx.role[static_cast<std::size_t>(b)] != Active) continue;
        if (pairExempt(&f, a, b)) continue;
        if (!f.distanceMode && !aabbOverlap(ctx.objects[static_cast<std::size_t>(a)],
                                            ctx.objects[static_cast<std::size_t>(b)]))
          continue;
        testPair(f, a, b);
      }
    }
  }
  // 3. Active bodies against the environment (broadphase).
  for (std::size_t i = 0; i < f.activeElements.size() && !f.done; ++i) {
    auto* obj = &ctx.objects[static_cast<std::size_t>(f.activeElements[i])];
    if (f.distanceMode) {
      ctx.environment.distance(obj, &f, distanceCallback);
    } else {
      ctx.environment.collide(obj, &f, broadphaseCallback);
    }
  }
  shared.unlock();
  release(std::move(ctxOwner));
}

CollisionWorld::Raster CollisionWorld::rasterizeEnvironment(const scene::SceneState& state,
                                                            const CollisionQuery& query,
                                                            const GridSpec& grid) const {
  Raster out;
  const auto cells = static_cast<std::size_t>(std::max(grid.width, 0)) *
                     static_cast<std::size_t>(std::max(grid.height, 0));
  out.occupied.assign(cells, 0);
  out.owner.assign(cells, -1);
  const auto& sc = *impl_->scene;
  const double h = grid.zMax - grid.zMin;
  if (cells == 0 || !(h > 0) || !(grid.resolution > 0)) return out;
  auto cellBox = std::make_shared<fcl::Boxd>(grid.resolution, grid.resolution, h);
  fcl::CollisionObjectd probe(cellBox);

  auto ctxOwner = impl_->acquire();
  std::shared_lock shared(impl_->geometryMutex);
  // The context's objects are reused here; its environment tree is marked
  // stale so the next query refreshes it.
  ctxOwner->objectsVersion = 0;
  // The environment of this query, decided the way checks decide it; the
  // roles are for this query only, so the next check recomputes its own.
  impl_->assignRoles(state, query, *ctxOwner);
  ctxOwner->rolesValid = false;
  const auto& robotIgnored = ctxOwner->robotIgnored;
  const auto& objectIgnored = ctxOwner->objectIgnored;
  const auto& objectActive = ctxOwner->objectActive;
  auto rasterElement = [&](int e, const Transform& world, int bodySlot) {
    fcl::CollisionObjectd& obj = ctxOwner->objects[static_cast<std::size_t>(e)];
    obj.setTransform(toFcl(world));
    obj.computeAABB();
    const auto& box = obj.getAABB();
    if (box.max_[2] < grid.zMin || box.min_[2] > grid.zMax) return;
    const int x0 =
        std::max(0, static_cast<int>(std::floor((box.min_[0] - grid.originX) / grid.resolution)));
    const int y0 =
        std::max(0, static_cast<int>(std::floor((box.min_[1] - grid.originY) / grid.resolution)));
    const int x1 =
        std::min(grid.width - 1,
                 static_cast<int>(std::floor((box.max_[0] - grid.originX) / grid.resolution)));
    const int y1 =
        std::min(grid.height - 1,
                 static_cast<int>(std::floor((box.max_[1] - grid.originY) / grid.resolution)));
    for (int cy = y0; cy <= y1; ++cy)
      for (int cx = x0; cx <= x1; ++cx) {
        const std::size_t idx =
            static_cast<std::size_t>(cy) * static_cast<std::size_t>(grid.width) +
            static_cast<std::size_t>(cx);
        if (out.occupied[idx]) continue;
        fcl::Transform3d t = fcl::Transform3d::Identity();
        t.translation() =
            Eigen::Vector3d(grid.originX + (cx + 0.5) * grid.resolution,
                            grid.originY + (cy + 0.5) * grid.resolution, grid.zMin + h / 2);
        probe.setTransform(t);
        probe.computeAABB();
        fcl::CollisionRequestd req;
        fcl::CollisionResultd res;
        fcl::collide(&probe, &obj, req, res);
        if (res.isCollision()) {
          out.occupied[idx] = 1;
          out.owner[idx] = bodySlot;
        }
      }
  };
  std::vector<Transform> poses;
  for (std::size_t r = 0; r < sc.robots.size(); ++r) {
    if (!sc.robots[r].articulated || robotIgnored[r]) continue;
    state.linkPoses(static_cast<int>(r), poses);
    for (int e : impl_->robotElements[r]) {
      const Element& el = impl_->elements[static_cast<std::size_t>(e)];
      BodyId body = el.body;
      auto it = std::find(out.bodies.begin(), out.bodies.end(), body);
      const int slot = static_cast<int>(it - out.bodies.begin());
      if (it == out.bodies.end()) out.bodies.push_back(body);
      rasterElement(e, poses[static_cast<std::size_t>(el.body.link)] * el.origin, slot);
    }
  }
  for (std::size_t o = 0; o < sc.objects.size(); ++o) {
    if (objectIgnored[o] || objectActive[o]) continue;
    const int slot = static_cast<int>(out.bodies.size());
    out.bodies.push_back({BodyId::Kind::Object, static_cast<int>(o), -1});
    const Transform pose = state.objectPose(static_cast<int>(o));
    for (int e : impl_->objectElements[o])
      rasterElement(e, pose * impl_->elements[static_cast<std::size_t>(e)].origin, slot);
  }
  shared.unlock();
  impl_->release(std::move(ctxOwner));
  return out;
}

void CollisionWorld::sceneBounds(const scene::SceneState& state, scene::Vec3& mn,
                                 scene::Vec3& mx) const {
  const double inf = std::numeric_limits<double>::infinity();
  mn = {inf, inf, inf};
  mx = {-inf, -inf, -inf};
  auto ctxOwner = impl_->acquire();
  std::shared_lock shared(impl_->geometryMutex);
  ctxOwner->objectsVersion = 0;  // transforms are overwritten below: refresh next time
  auto grow = [&](int e, const Transform& world) {
    fcl::CollisionObjectd& obj = ctxOwner->objects[static_cast<std::size_t>(e)];
    obj.setTransform(toFcl(world));
    obj.computeAABB();
    const auto& b = obj.getAABB();
    mn = {std::min(mn.x, b.min_[0]), std::min(mn.y, b.min_[1]), std::min(mn.z, b.min_[2])};
    mx = {std::max(mx.x, b.max_[0]), std::max(mx.y, b.max_[1]), std::max(mx.z, b.max_[2])};
  };
  const auto& sc = *impl_->scene;
  std::vector<Transform> poses;
  for (std::size_t r = 0; r < sc.robots.size(); ++r) {
    state.linkPoses(static_cast<int>(r), poses);
    for (int e : impl_->robotElements[r]) {
      const Element& el = impl_->elements[static_cast<std::size_t>(e)];
      grow(e, poses[static_cast<std::size_t>(el.body.link)] * el.origin);
    }
  }
  for (std::size_t o = 0; o < sc.objects.size(); ++o) {
    const Transform pose = state.objectPose(static_cast<int>(o));
    for (int e : impl_->objectElements[o])
      grow(e, pose * impl_->elements[static_cast<std::size_t>(e)].origin);
  }
  shared.unlock();
  impl_->release(std::move(ctxOwner));
}

namespace {

// Grows [mn, mx] by the exact world bounds of one shape at `world`.
void growByShape(const scene::Shape& shape, const Transform& world, scene::Vec3& mn,
                 scene::Vec3& mx) {
  auto grow = [&](scene::Vec3 lo, scene::Vec3 hi) {
    mn = {std::min(mn.x, lo.x), std::min(mn.y, lo.y), std::min(mn.z, lo.z)};
    mx = {std::max(mx.x, hi.x), std::max(mx.y, hi.y), std::max(mx.z, hi.z)};
  };
  const scene::Vec3 c = world.translation;
  const scene::Mat3& r = world.rotation;
  if (const auto* b = std::get_if<scene::Box>(&shape)) {
    const scene::Vec3 h = 0.5 * b->size;
    scene::Vec3 e;
    e.x = std::abs(r(0, 0)) * h.x + std::abs(r(0, 1)) * h.y + std::abs(r(0, 2)) * h.z;
    e.y = std::abs(r(1, 0)) * h.x + std::abs(r(1, 1)) * h.y + std::abs(r(1, 2)) * h.z;
    e.z = std::abs(r(2, 0)) * h.x + std::abs(r(2, 1)) * h.y + std::abs(r(2, 2)) * h.z;
    grow(c - e, c + e);
  } else if (const auto* cy = std::get_if<scene::Cylinder>(&shape)) {
    // Along world axis i: the axis' end caps reach |a_i| L/2 and the rim
    // r sqrt(1 - a_i^2), a the cylinder's axis in the world.
    const double a[3] = {r(0, 2), r(1, 2), r(2, 2)};
    double e[3];
    for (int i = 0; i < 3; ++i)
      e[i] =
          std::abs(a[i]) * cy->length / 2 + cy->radius * std::sqrt(std::max(0.0, 1 - a[i] * a[i]));
    grow({c.x - e[0], c.y - e[1], c.z - e[2]}, {c.x + e[0], c.y + e[1], c.z + e[2]});
  } else if (const auto* sp = std::get_if<scene::Sphere>(&shape)) {
    const scene::Vec3 e{sp->radius, sp->radius, sp->radius};
    grow(c - e, c + e);
  } else if (const auto* m = std::get_if<scene::MeshShape>(&shape)) {
    if (!m->mesh) return;
    for (const scene::Vec3& v : m->mesh->vertices) {
      const scene::Vec3 p =
          world * scene::Vec3{v.x * m->scale.x, v.y * m->scale.y, v.z * m->scale.z};
      grow(p, p);
    }
  }
}

}  // namespace

void CollisionWorld::bodyBounds(const scene::SceneState& state, const BodyId& body, scene::Vec3& mn,
                                scene::Vec3& mx) const {
  const double inf = std::numeric_limits<double>::infinity();
  mn = {inf, inf, inf};
  mx = {-inf, -inf, -inf};
  const auto& sc = *impl_->scene;
  if (body.kind == BodyId::Kind::Object) {
    if (body.index < 0 || static_cast<std::size_t>(body.index) >= sc.objects.size()) return;
    const Transform pose = state.objectPose(body.index);
    for (const auto& g : sc.objects[static_cast<std::size_t>(body.index)].geometry)
      growByShape(g.shape, pose * g.origin, mn, mx);
    return;
  }
  if (body.index < 0 || static_cast<std::size_t>(body.index) >= sc.robots.size()) return;
  const auto& links = sc.robots[static_cast<std::size_t>(body.index)].model->links();
  if (body.link < 0 || static_cast<std::size_t>(body.link) >= links.size()) return;
  const Transform pose = state.linkPose(body.index, body.link);
  for (const auto& g : links[static_cast<std::size_t>(body.link)].collisions)
    growByShape(g.shape, pose * g.origin, mn, mx);
}

CollisionReport CollisionWorld::checkStatic(const scene::SceneState& state) const {
  const auto& sc = *impl_->scene;
  CollisionQuery q;
  q.allContacts = true;
  q.maxContacts = std::numeric_limits<std::size_t>::max();
  for (std::size_t o = 0; o < sc.objects.size(); ++o)
    if (sc.objects[o].movable && !state.attachment(static_cast<int>(o)))
      q.extraActiveObjects.push_back(static_cast<int>(o));
  for (std::size_t r = 0; r < sc.robots.size(); ++r) {
    if (!sc.robots[r].articulated || sc.robots[r].model->dof() == 0) continue;
    CollisionQuery::MovingFurniture m;
    m.robot = static_cast<int>(r);
    for (std::size_t v = 0; v < sc.robots[r].model->dof(); ++v)
      m.variables.push_back(static_cast<int>(v));
    q.movingFurniture.push_back(std::move(m));
  }
  return check(state, q);
}

std::optional<ProbeHit> CollisionWorld::probeDown(const scene::SceneState& state, scene::Vec3 from,
                                                  double maxDrop,
                                                  const CollisionQuery& query) const {
  if (!(maxDrop > 0) || !std::isfinite(maxDrop) || !std::isfinite(from.x) ||
      !std::isfinite(from.y) || !std::isfinite(from.z))
    return std::nullopt;
  const auto& sc = *impl_->scene;
  constexpr double kWidth = 2e-4;      // the probe's cross-section, metres
  constexpr double kPrecision = 5e-5;  // bisection stops within this
  constexpr double kShortest = 1e-5;   // the probe from the point itself
  // A probe from `from` down by `length`: a box of that height under it.
  auto probeOf = [&](double length) {
    auto box = std::make_shared<fcl::Boxd>(kWidth, kWidth, length);
    auto obj = std::make_unique<fcl::CollisionObjectd>(box);
    fcl::Transform3d t = fcl::Transform3d::Identity();
    t.translation() = Eigen::Vector3d(from.x, from.y, from.z - length / 2);
    obj->setTransform(t);
    obj->computeAABB();
    return obj;
  };

  std::vector<bool> objectSkipped(sc.objects.size(), false), robotSkipped(sc.robots.size(), false);
  for (int o : query.ignoredObjects)
    if (o >= 0 && static_cast<std::size_t>(o) < sc.objects.size())
      objectSkipped[static_cast<std::size_t>(o)] = true;
  for (int r : query.ignoredRobots)
    if (r >= 0 && static_cast<std::size_t>(r) < sc.robots.size())
      robotSkipped[static_cast<std::size_t>(r)] = true;

  auto ctxOwner = impl_->acquire();
  std::shared_lock shared(impl_->geometryMutex);
  ctxOwner->objectsVersion = 0;  // transforms are overwritten below: refresh next time
  auto& objs = ctxOwner->objects;
  // The candidate elements, placed in this state.
  std::vector<int> candidates;
  auto place = [&](int e, const Transform& world) {
    auto& obj = objs[static_cast<std::size_t>(e)];
    obj.setTransform(toFcl(world));
    obj.computeAABB();
    candidates.push_back(e);
  };
  std::vector<Transform> poses;
  for (std::size_t r = 0; r < sc.robots.size(); ++r) {
    if (!sc.robots[r].articulated || robotSkipped[r]) continue;
    state.linkPoses(static_cast<int>(r), poses);
    for (int e : impl_->robotElements[r]) {
      const Element& el = impl_->elements[static_cast<std::size_t>(e)];
      place(e, poses[static_cast<std::size_t>(el.body.link)] * el.origin);
    }
  }
  for (std::size_t o = 0; o < sc.objects.size(); ++o) {
    if (objectSkipped[o]) continue;
    const auto& at = state.attachment(static_cast<int>(o));
    if (at && robotSkipped[static_cast<std::size_t>(at->robot)]) continue;  // left out with it
    const Transform pose = state.objectPose(static_cast<int>(o));
    for (int e : impl_->objectElements[o])
      place(e, pose * impl_->elements[static_cast<std::size_t>(e)].origin);
  }
  auto hits = [&](int e, const fcl::CollisionObjectd& probe) {
    auto& obj = objs[static_cast<std::size_t>(e)];
    if (!probe.getAABB().overlap(obj.getAABB())) return false;
    fcl::CollisionRequestd req;
    fcl::CollisionResultd res;
    fcl::collide(&probe, &obj, req, res);
    return res.isCollision();
  };
  std::optional<ProbeHit> best;
  const auto full = probeOf(maxDrop);
  for (int e : candidates) {
    if (!hits(e, *full)) continue;
    // The shortest probe that still meets this element, by bisection
    // (meeting is monotonic in the length: a longer probe contains a
    // shorter one).
    double lo = 0, hi = maxDrop;
    if (hits(e, *probeOf(kShortest))) {
      hi = 0;
    } else {
      lo = kShortest;
      if (best) {
        // Only a nearer body can change the answer.
        if (!hits(e, *probeOf(std::max(best->gap, kShortest)))) continue;
        hi = std::max(best->gap, kShortest);
      }
      while (hi - lo > kPrecision) {
        const double mid = (lo + hi) / 2;
        if (hits(e, *probeOf(mid)))
          hi = mid;
        else
          lo = mid;
      }
    }
    if (!best || hi < best->gap) {
      const BodyId body = impl_->elements[static_cast<std::size_t>(e)].body;
      best = ProbeHit{body, impl_->bodyName(body), hi};
    }
  }
  shared.unlock();
  impl_->release(std::move(ctxOwner));
  return best;
}

std::string CollisionReport::describe() const {
  std::string s;
  for (const auto& c : contacts) {
    if (!s.empty()) s += ", ";
    s += c.firstName + " vs " + c.secondName;
  }
  return s;
}

CollisionWorld::CollisionWorld(std::shared_ptr<const scene::Scene> scene)
    : CollisionWorld(std::move(scene), Options{}) {}
CollisionWorld::CollisionWorld(std::shared_ptr<const scene::Scene> scene, Options options)
    : impl_(std::make_unique<Impl>(std::move(scene), options)) {}
CollisionWorld::~CollisionWorld() = default;

const scene::Scene& CollisionWorld::scene() const { return *impl_->scene; }
const CollisionWorld::Options& CollisionWorld::options() const { return impl_->options; }
std::size_t CollisionWorld::elementCount() const { return impl_->elements.size(); }
std::size_t CollisionWorld::selfPairCount(int robot) const {
  return impl_->selfPairs.at(static_cast<std::size_t>(robot)).size();
}
std::string CollisionWorld::bodyName(const BodyId& body) const { return impl_->bodyName(body); }

CollisionReport CollisionWorld::check(const scene::SceneState& state,
                                      const CollisionQuery& query) const {
  CollisionReport report;
  impl_->run(state, query, &report, nullptr);
  return report;
}

DistanceReport CollisionWorld::distance(const scene::SceneState& state,
                                        const CollisionQuery& query) const {
  DistanceReport d;
  impl_->run(state, query, nullptr, &d);
  return d;
}

MotionCheckResult CollisionWorld::checkMotion(const scene::SceneState& state, int robot,
                                              std::span<const int> variables,
                                              const std::vector<std::vector<double>>& waypoints,
                                              const CollisionQuery& query,
                                              double resolution) const {
  MotionCheckResult out;
  if (resolution <= 0) resolution = impl_->options.defaultResolution;
  scene::SceneState s = state;
  std::vector<double> q(s.configuration(robot).begin(), s.configuration(robot).end());
  // The first waypoint is checked in full; after it only what the moving
  // variables carry can change.
  CollisionQuery moving = query;
  moving.movingRobot = robot;
  moving.movingVariables.assign(variables.begin(), variables.end());
  bool first = true;
  auto checkAt = [&](const std::vector<double>& values, std::size_t segment, double t) {
    for (std::size_t k = 0; k < variables.size(); ++k)
      q[static_cast<std::size_t>(variables[k])] = values[k];
    s.setConfiguration(robot, q);
    CollisionReport r = check(s, first ? query : moving);
    first = false;
    if (!r.collision) return true;
    out.valid = false;
    out.segment = segment;
    out.fraction = t;
    out.configuration = q;
    out.report = std::move(r);
    return false;
  };
  if (waypoints.empty()) return out;
  if (!checkAt(waypoints[0], 0, 0)) return out;
  std::vector<double> values(variables.size());
  for (std::size_t i = 0; i + 1 < waypoints.size(); ++i) {
    const auto& a = waypoints[i];
    const auto& b = waypoints[i + 1];
    double span = 0;
    for (std::size_t k = 0; k < variables.size(); ++k) span = std::max(span, std::abs(b[k] - a[k]));
    const auto steps = static_cast<std::size_t>(std::ceil(span / resolution));
    for (std::size_t st = 1; st <= std::max<std::size_t>(steps, 1); ++st) {
      const double t = steps == 0 ? 1.0 : static_cast<double>(st) / static_cast<double>(steps);
      for (std::size_t k = 0; k < variables.size(); ++k) values[k] = a[k] + t * (b[k] - a[k]);
      if (!checkAt(values, i, t)) return out;
    }
  }
  return out;
}

bool CollisionWorld::motionValid(const scene::SceneState& state, int robot,
                                 std::span<const int> variables,
                                 const std::vector<std::vector<double>>& waypoints,
                                 const CollisionQuery& query, double resolution) const {
  if (resolution <= 0) resolution = impl_->options.defaultResolution;
  if (waypoints.empty()) return true;
  scene::SceneState s = state;
  std::vector<double> q(s.configuration(robot).begin(), s.configuration(robot).end());
  CollisionQuery full = query;
  full.reportContacts = false;  // the answer alone: stop at the first colliding pair
  CollisionQuery moving = full;
  moving.movingRobot = robot;
  moving.movingVariables.assign(variables.begin(), variables.end());
  std::vector<double> values(variables.size());
  // State t of segment i exactly as checkMotion computes it (a + t (b - a),
  // the end included), so the states are bit for bit the same.
  auto valid = [&](std::size_t i, double t, const CollisionQuery& qq) {
    const auto& a = waypoints[i];
    const auto& b = waypoints[std::min(i + 1, waypoints.size() - 1)];
    for (std::size_t k = 0; k < variables.size(); ++k)
      q[static_cast<std::size_t>(variables[k])] = t == 0 ? a[k] : a[k] + t * (b[k] - a[k]);
    s.setConfiguration(robot, q);
    return !check(s, qq).collision;
  };
  if (!valid(0, 0, full)) return false;
  std::vector<std::size_t> steps(waypoints.size() - 1);
  for (std::size_t i = 0; i + 1 < waypoints.size(); ++i) {
    double span = 0;
    for (std::size_t k = 0; k < variables.size(); ++k)
      span = std::max(span, std::abs(waypoints[i + 1][k] - waypoints[i][k]));
    steps[i] = static_cast<std::size_t>(std::ceil(span / resolution));
    if (!valid(i, 1.0, moving)) return false;
  }
  for (std::size_t i = 0; i + 1 < waypoints.size(); ++i)
    for (const std::size_t st : bisectionOrder(steps[i]))
      if (!valid(i, static_cast<double>(st) / static_cast<double>(steps[i]), moving)) return false;
  return true;
}

}  // namespace tasp::collision
