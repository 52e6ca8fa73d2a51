// core/collision's conservative proxies (CollisionWorld::Geometry::Proxy):
// the grown hull encloses every vertex of every shipped mesh, and a proxy
// world answers exactly like an exact world (collision, contact pairs and
// their order) over random states of the shipped scenes, colliding ones
// included.
#include <gtest/gtest.h>

#include <filesystem>
#include <random>

#include "tasp/collision/collision.hpp"
#include "tasp/collision/convex_hull.hpp"
#include "tasp/scene/mesh.hpp"
#include "tasp/scene/scene_file.hpp"

using namespace tasp;
using namespace tasp::scene;
using collision::CollisionQuery;
using collision::CollisionWorld;
namespace fs = std::filesystem;

namespace {

// The margin CollisionWorld's proxies are grown by (collision.hpp: 0.1 mm).
constexpr double kMargin = 1e-4;

std::vector<fs::path> meshFiles(const fs::path& root) {
  std::vector<fs::path> out;
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    if (!e.is_regular_file()) continue;
    std::string ext = e.path().extension().string();
    for (auto& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (ext == ".stl" || ext == ".dae" || ext == ".obj") out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

CollisionWorld::Options mode(CollisionWorld::Geometry g) {
  CollisionWorld::Options o;
  o.geometry = g;
  return o;
}

std::string contactsText(const collision::CollisionReport& r) {
  std::string s = r.collision ? "collision: " : "clear: ";
  return s + r.describe();
}

}  // namespace

TEST(ConvexHull, GrownHullOfACubeHasItsFacesMarginOutside) {
  std::vector<Vec3> cube;
  for (int i = 0; i < 8; ++i)
    cube.push_back({i & 1 ? 1.0 : -1.0, i & 2 ? 1.0 : -1.0, i & 4 ? 1.0 : -1.0});
  cube.push_back({0, 0, 0});  // inside: not a hull vertex
  const auto hull = collision::enclosingHull(cube, 0.01);
  ASSERT_TRUE(hull);
  EXPECT_EQ(hull->vertices.size(), 8u);
  EXPECT_EQ(hull->triangles.size(), 12u);  // two per face
  // Each face plane of the cube (distance 1 from the centre) lies at 1.01.
  for (std::size_t f = 0; f < hull->normals.size(); ++f)
    EXPECT_NEAR(hull->offsets[f], -1.01, 1e-12) << f;
}

TEST(ConvexHull, FlatOrTooFewPointsHaveNoHull) {
  EXPECT_FALSE(collision::enclosingHull(std::vector<Vec3>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, 0));
  const std::vector<Vec3> square{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {0.5, 0.5, 0}};
  EXPECT_FALSE(collision::enclosingHull(square, kMargin));
}

// Every vertex of every mesh shipped with the projects and the tests lies
// inside every face plane of its grown hull by at least the margin (less
// 1 nm for rounding), so the proxy encloses the mesh's triangles.
TEST(ConvexHull, EnclosesEveryVertexOfEveryShippedMeshByTheMargin) {
  const fs::path models = TASP_MODELS;
  std::vector<fs::path> files = meshFiles(models);
  for (const auto& f : meshFiles(fs::path(TASP_TEST_DATA) / "scenes")) files.push_back(f);
  ASSERT_GE(files.size(), 100u);
  std::size_t hulls = 0;
  for (const fs::path& file : files) {
    const MeshLoadResult m = loadMesh(file.string());
    ASSERT_TRUE(m.mesh) << file << ": " << m.error;
    const auto hull = collision::enclosingHull(m.mesh->vertices, kMargin);
    if (!hull) continue;  // flat: such a mesh has no proxy
    ++hulls;
    ASSERT_EQ(hull->normals.size(), hull->triangles.size());
    double worst = -std::numeric_limits<double>::infinity();
    for (const Vec3& v : m.mesh->vertices)
      for (std::size_t t = 0; t < hull->normals.size(); ++t)
        worst = std::max(worst, dot(hull->normals[t], v) + hull->offsets[t]);
    EXPECT_LE(worst, -kMargin + 1e-9) << file;
    // The triangles face outwards (FCL's convex type reads them so).
    for (std::size_t t = 0; t < hull->triangles.size(); ++t) {
      const auto& tri = hull->triangles[t];
      const Vec3 a = hull->vertices[static_cast<std::size_t>(tri[0])];
      const Vec3 n = cross(hull->vertices[static_cast<std::size_t>(tri[1])] - a,
                           hull->vertices[static_cast<std::size_t>(tri[2])] - a);
      EXPECT_GE(dot(n, hull->normals[t]), 0) << file << " triangle " << t;
    }
  }
  EXPECT_GE(hulls, files.size() - 5) << "nearly every shipped mesh has volume";
}

// Random states of every shipped project's scene: the robots' joints
// anywhere in their limits or near their initial values (a mobile base
// within 1.5 m), movable objects shifted by up to 0.3 m. The proxy world
// must give the exact world's report, contact for contact, with all
// contacts and with the first only.
TEST(CollisionProxy, AnswersLikeTheExactGeometryOnRandomStatesOfShippedScenes) {
  const fs::path projects = fs::path(TASP_MODELS).parent_path();
  std::vector<fs::path> scenes;
  for (const auto& e : fs::directory_iterator(projects))
    if (fs::exists(e.path() / "scene.yaml")) scenes.push_back(e.path() / "scene.yaml");
  std::sort(scenes.begin(), scenes.end());
  ASSERT_GE(scenes.size(), 5u);
  std::size_t colliding = 0, clear = 0, loaded = 0;
  for (const fs::path& file : scenes) {
    MeshCache meshes;
    const SceneLoadResult sl = loadScene(file.string(), meshes);
    ASSERT_TRUE(sl.scene) << file << ": " << sl.diagnostics.formatAll();
    ++loaded;
    const auto sc = sl.scene;
    const CollisionWorld exact(sc, mode(CollisionWorld::Geometry::Exact));
    const CollisionWorld proxy(sc, mode(CollisionWorld::Geometry::Proxy));
    std::mt19937_64 rng(17);
    std::uniform_real_distribution<double> unit(0, 1);
    const SceneState initial(sc);
    for (int i = 0; i < 150; ++i) {
      SceneState st = initial;
      const bool wide = i % 2 == 0;
      for (std::size_t r = 0; r < sc->robots.size(); ++r) {
        const auto& vars = sc->robots[r].model->variables();
        std::vector<double> q(initial.configuration(static_cast<int>(r)).begin(),
                              initial.configuration(static_cast<int>(r)).end());
        for (std::size_t v = 0; v < vars.size(); ++v) {
          double lo = vars[v].lower, hi = vars[v].upper;
          if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi) || hi - lo > 20 || !wide) {
            lo = std::max(std::isfinite(vars[v].lower) ? vars[v].lower : -1e9,
                          q[v] - (wide ? 1.5 : 0.4));
            hi = std::min(std::isfinite(vars[v].upper) ? vars[v].upper : 1e9,
                          q[v] + (wide ? 1.5 : 0.4));
            if (!(hi > lo)) continue;
          }
          q[v] = lo + unit(rng) * (hi - lo);
        }
        st.setConfiguration(static_cast<int>(r), q);
      }
      for (std::size_t o = 0; o < sc->objects.size(); ++o) {
        if (!sc->objects[o].movable) continue;
        Transform p = st.objectPose(static_cast<int>(o));
        p.translation = p.translation +
                        Vec3{0.6 * unit(rng) - 0.3, 0.6 * unit(rng) - 0.3, 0.6 * unit(rng) - 0.3};
        st.setObjectPose(static_cast<int>(o), p);
      }
      CollisionQuery all;
      all.allContacts = true;
      all.maxContacts = 1000;
      // Movable objects active too, so object meshes meet robots and furniture.
      for (std::size_t o = 0; o < sc->objects.size(); ++o)
        if (sc->objects[o].movable && i % 3 == 0)
          all.extraActiveObjects.push_back(static_cast<int>(o));
      const auto e = exact.check(st, all);
      const auto p = proxy.check(st, all);
      ASSERT_EQ(contactsText(p), contactsText(e)) << file << " state " << i;
      (e.collision ? colliding : clear)++;
      CollisionQuery first = all;
      first.allContacts = false;
      ASSERT_EQ(contactsText(proxy.check(st, first)), contactsText(exact.check(st, first)))
          << file << " state " << i;
    }
  }
  EXPECT_EQ(loaded, scenes.size());
  // Both kinds of state were checked, so the test can fail either way.
  EXPECT_GT(colliding, 100u);
  EXPECT_GT(clear, 100u);
}
