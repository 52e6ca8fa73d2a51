// Mesh loading through assimp. The loader decides which importer may read a
// file (by extension and by its first bytes) and calls that importer
// directly, so only the STL, COLLADA and OBJ importers are ever used. The
// importer reads a copy of the file in memory, checked first against the
// limits (mesh_precheck.hpp), and can open no file at all.
#include "tasp/scene/mesh.hpp"

#include <assimp/BaseImporter.h>
#include <assimp/MemoryIOWrapper.h>
#include <assimp/config.h>
#include <assimp/scene.h>
#include <sys/stat.h>

#include <algorithm>
#include <array>
#include <assimp/Importer.hpp>
#include <cctype>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <string_view>
#include <system_error>

#include "mesh_precheck.hpp"
#include "tasp/common/diagnostics.hpp"
#include "tasp/common/files.hpp"
#include "tasp/common/isolated_call.hpp"

namespace tasp::scene {

namespace {

enum class Format { Stl, Collada, Obj, Unsupported };

Format formatOf(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".stl") return Format::Stl;
  if (ext == ".dae") return Format::Collada;
  if (ext == ".obj") return Format::Obj;
  return Format::Unsupported;
}

// Returns "" when the file's content matches its format, else why not.
std::string sniff(Format format, const std::string& text) {
  const std::uintmax_t size = text.size();
  const std::string head = text.substr(0, 4096);
  switch (format) {
    case Format::Stl: {
      if (size >= 84) {
        std::uint32_t count = 0;
        std::memcpy(&count, head.data() + 80, 4);
        if (size == 84 + 50 * static_cast<std::uintmax_t>(count))
          return count == 0 ? "mesh has no triangles" : "";
      }
      std::size_t i = 0;
      while (i < head.size() && std::isspace(static_cast<unsigned char>(head[i]))) ++i;
      if (head.compare(i, 5, "solid") == 0 && head.find('\0') == std::string::npos) return "";
      if (size >= 84) return "binary STL header does not match the file size";
      return "not an STL file";
    }
    case Format::Collada:
      if (head.find("<COLLADA") != std::string::npos) return "";
      return "no <COLLADA> element at the start of the file";
    case Format::Obj:
      if (head.find('\0') == std::string::npos) return "";
      return "an OBJ file must be text";
    case Format::Unsupported: break;
  }
  return "unsupported mesh format (expected .stl, .dae or .obj)";
}

// Runs in the isolated child (see loadMesh): assimp's import of the checked
// text, then the conversion to one triangle soup with every index checked.
// Returns the mesh, or the reason (without the "mesh 'path': " prefix) in
// `error`.
MeshLoadResult importChecked(Format format, std::string_view text, const MeshLimits& limits) {
  auto fail = [](const std::string& why) { return MeshLoadResult{nullptr, why}; };
  // The importer for the format is called directly, so no other assimp
  // importer can ever see the file (assimp's ReadFile would try every
  // importer by content when the expected one declines a file). The
  // post-processing we need (node transforms applied, polygons as
  // triangles) is done below, with every index checked.
  Assimp::Importer importer;
  // ROS convention: COLLADA <up_axis> is ignored (projects/models/README.md).
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  const char* extension = format == Format::Stl       ? ".stl"
                          : format == Format::Collada ? ".dae"
                                                      : ".obj";
  Assimp::BaseImporter* reader = importer.GetImporter(extension);
  if (reader == nullptr) return fail(std::string("assimp has no importer for ") + extension);
  reader->SetupProperties(&importer);
  // The importer reads the checked copy, under assimp's name for a memory
  // file; it has no fallback, so it can open no other file (OBJ `mtllib`).
  Assimp::MemoryIOSystem memory(reinterpret_cast<const std::uint8_t*>(text.data()), text.size(),
                                nullptr);
  const std::unique_ptr<aiScene> scene(
      reader->ReadFile(&importer, std::string(AI_MEMORYIO_MAGIC_FILENAME) + extension, &memory));
  if (!scene) return fail("cannot import: " + tasp::printable(reader->GetErrorText(), 200));

  auto mesh = std::make_shared<TriangleMesh>();
  std::size_t triangles = 0;
  // Every mesh a node names, with the node's accumulated transform.
  struct Pending {
    const aiNode* node;
    aiMatrix4x4 parent;
    std::size_t depth;
  };
  std::vector<Pending> stack;
  if (scene->mRootNode) stack.push_back({scene->mRootNode, aiMatrix4x4(), 0});
  std::size_t nodes = 0;
  while (!stack.empty()) {
    const Pending p = stack.back();
    stack.pop_back();
    if (++nodes > 1'000'000 || p.depth > 1000)
      return fail("node hierarchy is too large or too deep");
    const aiMatrix4x4 world = p.parent * p.node->mTransformation;
    for (unsigned k = 0; k < p.node->mNumMeshes; ++k) {
      const unsigned index = p.node->mMeshes[k];
      if (index >= scene->mNumMeshes || scene->mMeshes[index] == nullptr)
        return fail("a node names mesh " + std::to_string(index) + " that does not exist");
      const aiMesh* m = scene->mMeshes[index];
      const auto base = static_cast<std::uint32_t>(mesh->vertices.size());
      if (mesh->vertices.size() + m->mNumVertices > 3 * limits.maxTriangles)
        return fail("more than " + std::to_string(3 * limits.maxTriangles) + " vertices");
      for (unsigned v = 0; v < m->mNumVertices; ++v) {
        const aiVector3D q = world * m->mVertices[v];
        if (!std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z))
          return fail("vertex " + std::to_string(v) + " is not a finite number");
        if (std::max({std::abs(q.x), std::abs(q.y), std::abs(q.z)}) > kMaxMagnitude)
          return fail("vertex " + std::to_string(v) +
                      " is more than 1e6 units from the origin (the limit of every coordinate)");
        mesh->vertices.push_back({q.x, q.y, q.z});
      }
      for (unsigned f = 0; f < m->mNumFaces; ++f) {
        const aiFace& face = m->mFaces[f];
        for (unsigned i = 0; i < face.mNumIndices; ++i)
          if (face.mIndices[i] >= m->mNumVertices)
            return fail("face " + std::to_string(f) + " names a vertex that does not exist");
        // Points and lines carry no volume; polygons become triangle fans.
        for (unsigned i = 2; i < face.mNumIndices; ++i) {
          if (++triangles > limits.maxTriangles)
            return fail("more than " + std::to_string(limits.maxTriangles) +
                        " triangles, over the limit of " + std::to_string(limits.maxTriangles));
          mesh->triangles.push_back(
              {base + face.mIndices[0], base + face.mIndices[i - 1], base + face.mIndices[i]});
        }
      }
    }
    for (unsigned c = 0; c < p.node->mNumChildren; ++c)
      if (p.node->mChildren[c]) stack.push_back({p.node->mChildren[c], world, p.depth + 1});
  }
  if (mesh->triangles.empty()) return fail("mesh has no triangles");
  return {std::move(mesh), {}};
}

// The child's answer on the pipe: 'M', the vertex and triangle counts, the
// raw arrays; or 'E' and the reason.
std::string encode(const MeshLoadResult& r) {
  if (!r.mesh) return "E" + r.error;
  const TriangleMesh& m = *r.mesh;
  const std::uint64_t counts[2] = {m.vertices.size(), m.triangles.size()};
  std::string out = "M";
  out.append(reinterpret_cast<const char*>(counts), sizeof counts);
  out.append(reinterpret_cast<const char*>(m.vertices.data()), m.vertices.size() * sizeof(Vec3));
  out.append(reinterpret_cast<const char*>(m.triangles.data()),
             m.triangles.size() * sizeof(m.triangles[0]));
  return out;
}

MeshLoadResult decode(const std::string& bytes, const MeshLimits& limits) {
  if (!bytes.empty() && bytes[0] == 'E') return {nullptr, bytes.substr(1)};
  std::uint64_t counts[2] = {0, 0};
  if (bytes.size() < 1 + sizeof counts || bytes[0] != 'M')
    return {nullptr, "the importer's answer is malformed"};
  std::memcpy(counts, bytes.data() + 1, sizeof counts);
  using Triangle = std::array<std::uint32_t, 3>;
  if (counts[0] > 3 * limits.maxTriangles || counts[1] > limits.maxTriangles ||
      bytes.size() != 1 + sizeof counts + counts[0] * sizeof(Vec3) + counts[1] * sizeof(Triangle))
    return {nullptr, "the importer's answer is malformed"};
  auto mesh = std::make_shared<TriangleMesh>();
  mesh->vertices.resize(counts[0]);
  mesh->triangles.resize(counts[1]);
  const char* at = bytes.data() + 1 + sizeof counts;
  std::memcpy(mesh->vertices.data(), at, counts[0] * sizeof(Vec3));
  std::memcpy(mesh->triangles.data(), at + counts[0] * sizeof(Vec3), counts[1] * sizeof(Triangle));
  for (const Triangle& t : mesh->triangles)
    for (std::uint32_t i : t)
      if (i >= counts[0]) return {nullptr, "the importer's answer is malformed"};
  return {std::move(mesh), {}};
}

// The copy that imports, one per memory bound (in practice one): it keeps
// its heap warm from one mesh to the next. Requests are the format, the
// triangle limit and the checked text.
IsolatedWorker& importWorker(std::size_t memoryBytes) {
  static std::mutex mutex;
  static std::map<std::size_t, std::unique_ptr<IsolatedWorker>> workers;
  std::lock_guard lock(mutex);
  auto& w = workers[memoryBytes];
  if (!w) {
    IsolationLimits limits;
    limits.memoryBytes = memoryBytes;
    limits.maxResultBytes = std::size_t{1} << 30;
    w = std::make_unique<IsolatedWorker>(
        [](const std::string& request) {
          MeshLimits inChild;
          std::uint64_t maxTriangles = 0;
          if (request.size() < 1 + sizeof maxTriangles) return std::string("Ebad request");
          std::memcpy(&maxTriangles, request.data() + 1, sizeof maxTriangles);
          inChild.maxTriangles = maxTriangles;
          const auto format = static_cast<Format>(request[0]);
          return encode(importChecked(
              format, std::string_view(request).substr(1 + sizeof maxTriangles), inChild));
        },
        limits);
  }
  return *w;
}

}  // namespace

MeshLoadResult loadMesh(const std::string& path, const MeshLimits& limits) {
  auto fail = [&](const std::string& why) {
    return MeshLoadResult{nullptr, "mesh '" + path + "': " + why};
  };
  const Format format = formatOf(path);
  if (format == Format::Unsupported)
    return fail("unsupported mesh format (expected .stl, .dae or .obj)");
  std::error_code ec;
  FileText file = readRegularFile(path, limits.maxFileBytes);
  if (!file.text) {
    if (file.error == "does not exist") return fail("file not found");
    if (file.tooLarge)
      return fail("file is " + std::to_string(file.size) + " bytes, over the limit of " +
                  std::to_string(limits.maxFileBytes));
    return fail("file " + file.error);
  }
  const std::string& text = *file.text;
  if (text.empty()) return fail("file is empty");
  if (std::string why = sniff(format, text); !why.empty()) return fail(why);
  const std::string over = format == Format::Stl       ? detail::precheckStl(text, limits)
                           : format == Format::Collada ? detail::precheckCollada(text, limits)
                                                       : detail::precheckObj(text, limits);
  if (!over.empty()) return fail(over);

  // Assimp runs in a forked copy of this process, bounded in time and
  // memory (tasp/common/isolated_call.hpp): Debian's assimp 5.2 crashes on
  // some malformed files (a COLLADA float_array shorter than its accessor)
  // and allocates gigabytes for others, which no pre-check foresees; the
  // copy ends, the caller gets the reason.
  std::string request(1, static_cast<char>(format));
  const std::uint64_t maxTriangles = limits.maxTriangles;
  request.append(reinterpret_cast<const char*>(&maxTriangles), sizeof maxTriangles);
  request += text;
  const IsolatedResult imported =
      importWorker(limits.importMemoryBytes).call(request, limits.importSeconds);
  if (imported.status != IsolatedResult::Status::Ok)
    return fail("assimp's importer " + imported.error);
  MeshLoadResult result = decode(imported.bytes, limits);
  if (!result.mesh) return fail(result.error);
  std::const_pointer_cast<TriangleMesh>(result.mesh)->sourcePath =
      std::filesystem::absolute(path, ec).lexically_normal().string();
  return result;
}

namespace {

// Device, inode, size and modification time: one file however it is reached.
std::string identityOf(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return "";
  return std::to_string(st.st_dev) + ":" + std::to_string(st.st_ino) + ":" +
         std::to_string(st.st_size) + ":" + std::to_string(st.st_mtim.tv_sec) + "." +
         std::to_string(st.st_mtim.tv_nsec);
}

}  // namespace

MeshLoadResult MeshCache::load(const std::string& resolvedPath) {
  const std::string identity = identityOf(resolvedPath);
  {
    std::lock_guard lock(mutex_);
    if (auto it = loaded_.find(resolvedPath); it != loaded_.end()) return it->second;
    if (!identity.empty())
      if (auto it = byIdentity_.find(identity); it != byIdentity_.end())
        return loaded_.emplace(resolvedPath, it->second).first->second;
  }
  // Import outside the lock: two threads may import the same file once each,
  // which is harmless; the first result stored wins.
  MeshLoadResult result = loadMesh(resolvedPath, limits_);
  std::lock_guard lock(mutex_);
  if (auto it = loaded_.find(resolvedPath); it != loaded_.end()) return it->second;
  if (result.mesh) {
    const std::size_t n = result.mesh->triangles.size();
    if (cachedTriangles_ + n > limits_.maxCachedTriangles)
      result = {nullptr, "mesh '" + resolvedPath +
                             "': the meshes loaded so far and this one have " +
                             std::to_string(cachedTriangles_ + n) +
                             " triangles together, over the limit of " +
                             std::to_string(limits_.maxCachedTriangles) + " for one project"};
    else
      cachedTriangles_ += n;
  }
  if (!identity.empty() && result.mesh) byIdentity_.emplace(identity, result);
  return loaded_.emplace(resolvedPath, std::move(result)).first->second;
}

}  // namespace tasp::scene
