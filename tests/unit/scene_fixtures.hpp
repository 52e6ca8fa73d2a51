#pragma once
// Small scenes built in code for the collision and motion tests.
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "tasp/scene/robot.hpp"
#include "tasp/scene/scene.hpp"

namespace tasp::test {

inline const std::string kModels = TASP_MODELS;

inline scene::MeshCache& meshCache() {
  static scene::MeshCache cache;
  return cache;
}

inline std::shared_ptr<const scene::RobotModel> model(const std::string& rel) {
  auto r = scene::loadRobot(kModels + "/" + rel, meshCache());
  if (!r.robot) ADD_FAILURE() << r.diagnostics.formatAll();
  return r.robot;
}

inline scene::RobotInstance robot(const std::string& name, const std::string& rel,
                                  const scene::Transform& base = scene::Transform::identity()) {
  scene::RobotInstance r;
  r.name = name;
  r.model = model(rel);
  r.basePose = base;
  if (r.model) r.initial = r.model->neutralConfiguration();
  return r;
}

inline scene::SceneObject box(const std::string& name, scene::Vec3 size, scene::Vec3 at,
                              bool movable = false) {
  scene::SceneObject o;
  o.name = name;
  o.geometry.push_back({scene::Box{size}, scene::Transform::identity(), ""});
  o.pose = scene::Transform::fromTranslation(at);
  o.movable = movable;
  return o;
}

// A rigid object with every collision element of a one-link URDF.
inline scene::SceneObject urdfObject(const std::string& name, const std::string& rel,
                                     scene::Vec3 at) {
  scene::SceneObject o;
  o.name = name;
  o.model = model(rel);
  o.pose = scene::Transform::fromTranslation(at);
  if (o.model)
    for (const auto& g : o.model->links()[0].collisions) o.geometry.push_back(g);
  return o;
}

// A one-link robot: a box on a prismatic joint along x (for exact checks).
inline scene::RobotInstance slider(const std::string& name, double size, double lower,
                                   double upper) {
  std::vector<scene::Link> links(2);
  links[0].name = "rail";
  links[1].name = "block";
  links[1].collisions.push_back({scene::Box{{size, size, size}}, scene::Transform::identity(), ""});
  scene::Joint j;
  j.name = "x";
  j.type = scene::JointType::Prismatic;
  j.parentLink = 0;
  j.childLink = 1;
  j.axis = {1, 0, 0};
  j.limits = {lower, upper, 1.0, 1.0};
  std::string error;
  scene::RobotInstance r;
  r.name = name;
  r.model = scene::RobotModel::build("slider", "", links, {j}, error);
  EXPECT_TRUE(r.model) << error;
  r.initial = {0.0};
  r.groups.push_back({"x", {0}, false});
  return r;
}

}  // namespace tasp::test
