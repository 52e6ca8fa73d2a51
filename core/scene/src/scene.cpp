#include "tasp/scene/scene.hpp"

#include <algorithm>
#include <atomic>
#include <stdexcept>

namespace tasp::scene {

namespace {
std::uint64_t nextStamp() {
  static std::atomic<std::uint64_t> counter{0};
  return counter.fetch_add(1, std::memory_order_relaxed) + 1;
}
}  // namespace

bool AllowedCollisions::allowed(int a, int b) const {
  if (a > b) std::swap(a, b);
  return std::any_of(entries.begin(), entries.end(),
                     [&](const Entry& e) { return e.first == a && e.second == b; });
}

const JointGroup* RobotInstance::findGroup(std::string_view n) const {
  for (const auto& g : groups)
    if (g.name == n) return &g;
  return nullptr;
}
const EndEffector* RobotInstance::findEndEffector(std::string_view n) const {
  for (const auto& e : endEffectors)
    if (e.name == n) return &e;
  return nullptr;
}

std::optional<int> Scene::findRobot(std::string_view n) const {
  for (std::size_t i = 0; i < robots.size(); ++i)
    if (robots[i].name == n) return static_cast<int>(i);
  return std::nullopt;
}
std::optional<int> Scene::findObject(std::string_view n) const {
  for (std::size_t i = 0; i < objects.size(); ++i)
    if (objects[i].name == n) return static_cast<int>(i);
  return std::nullopt;
}
const NamedPose* Scene::findLocation(std::string_view n) const {
  for (const auto& l : locations)
    if (l.name == n) return &l;
  return nullptr;
}
const Region* Scene::findRegion(std::string_view n) const {
  for (const auto& r : regions)
    if (r.name == n) return &r;
  return nullptr;
}

SceneState::SceneState(std::shared_ptr<const Scene> scene) : scene_(std::move(scene)) {
  if (!scene_) throw std::invalid_argument("SceneState needs a scene");
  for (const auto& r : scene_->robots)
    robots_.push_back(std::make_shared<RobotPart>(RobotPart{r.initial, r.basePose, 0}));
  // Stamp 0 means "as the scene file placed it", so states freshly made from
  // one scene share their cache keys; writes draw stamps from 1 upwards.
  objects_ = std::make_shared<Objects>();
  objects_->version = 0;
  for (const auto& o : scene_->objects) {
    std::optional<Attachment> held;
    if (o.attachedTo)
      held = Attachment{o.attachedTo->robot, o.attachedTo->link,
                        linkPose(o.attachedTo->robot, o.attachedTo->link).inverse() * o.pose};
    objects_->items.push_back({o.pose, held});
  }
}

SceneState::RobotPart& SceneState::writableRobot(int robot) {
  auto& part = robots_.at(static_cast<std::size_t>(robot));
  if (part.use_count() > 1) part = std::make_shared<RobotPart>(*part);
  part->version = nextStamp();
  return *part;
}

SceneState::Objects& SceneState::writableObjects() {
  if (objects_.use_count() > 1) objects_ = std::make_shared<Objects>(*objects_);
  objects_->version = nextStamp();
  return *objects_;
}

std::span<const double> SceneState::configuration(int robot) const {
  return robots_.at(static_cast<std::size_t>(robot))->q;
}

void SceneState::setConfiguration(int robot, std::span<const double> q) {
  RobotPart& part = writableRobot(robot);
  if (q.size() != part.q.size())
    throw std::invalid_argument("configuration of robot '" +
                                scene_->robots[static_cast<std::size_t>(robot)].name + "' has " +
                                std::to_string(part.q.size()) + " variables, " +
                                std::to_string(q.size()) + " given");
  std::copy(q.begin(), q.end(), part.q.begin());
}

void SceneState::setVariable(int robot, int variable, double value) {
  writableRobot(robot).q.at(static_cast<std::size_t>(variable)) = value;
}

const Transform& SceneState::basePose(int robot) const {
  return robots_.at(static_cast<std::size_t>(robot))->base;
}

void SceneState::setBasePose(int robot, const Transform& pose) { writableRobot(robot).base = pose; }

Transform SceneState::objectPose(int object) const {
  const ObjectPart& o = objects_->items.at(static_cast<std::size_t>(object));
  if (!o.attached) return o.pose;
  return linkPose(o.attached->robot, o.attached->link) * o.attached->linkToObject;
}

void SceneState::setObjectPose(int object, const Transform& pose) {
  ObjectPart& o = writableObjects().items.at(static_cast<std::size_t>(object));
  o.pose = pose;
  o.attached.reset();
}

const std::optional<Attachment>& SceneState::attachment(int object) const {
  return objects_->items.at(static_cast<std::size_t>(object)).attached;
}

void SceneState::attach(int object, int robot, int link) {
  const Transform world = objectPose(object);
  const Transform linkWorld = linkPose(robot, link);
  ObjectPart& o = writableObjects().items.at(static_cast<std::size_t>(object));
  o.attached = Attachment{robot, link, linkWorld.inverse() * world};
}

void SceneState::detach(int object) {
  const Transform world = objectPose(object);
  ObjectPart& o = writableObjects().items.at(static_cast<std::size_t>(object));
  o.attached.reset();
  o.pose = world;
}

void SceneState::linkPoses(int robot, std::vector<Transform>& out) const {
  const RobotPart& part = *robots_.at(static_cast<std::size_t>(robot));
  scene_->robots[static_cast<std::size_t>(robot)].model->forwardKinematics(part.base, part.q, out);
}

Transform SceneState::linkPose(int robot, int link) const {
  std::vector<Transform> poses;
  linkPoses(robot, poses);
  return poses.at(static_cast<std::size_t>(link));
}

std::uint64_t SceneState::objectsVersion() const { return objects_->version; }
std::uint64_t SceneState::robotVersion(int robot) const {
  return robots_.at(static_cast<std::size_t>(robot))->version;
}

}  // namespace tasp::scene
