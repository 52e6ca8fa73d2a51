#include "tasp/project/project.hpp"

#include <filesystem>

namespace tasp::project {

const SkillSpec* Project::findSkillForAction(std::string_view action) const {
  for (const SkillSpec& s : skills)
    if (s.action == action) return &s;
  return nullptr;
}

const ObjectSpec* Project::findObject(std::string_view name) const {
  for (const ObjectSpec& o : objects)
    if (o.name == name) return &o;
  return nullptr;
}

std::string Project::resolve(const std::string& relative) const {
  namespace fs = std::filesystem;
  const fs::path p(relative);
  if (p.is_absolute() || path.empty()) return p.lexically_normal().string();
  return (fs::path(path).parent_path() / p).lexically_normal().string();
}

}  // namespace tasp::project
