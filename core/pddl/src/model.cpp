#include "tasp/pddl/model.hpp"

#include <unordered_set>

namespace tasp::pddl {

bool Domain::usesActionCosts() const {
  for (const auto& r : requirements) {
    if (r.text == ":action-costs") return true;
  }
  for (const auto& f : functions) {
    if (f.name.text == "total-cost") return true;
  }
  return false;
}

TypeHierarchy::TypeHierarchy(const Domain& domain) {
  for (const auto& t : domain.types) {
    if (t.name.text == "object") continue;
    parent_[t.name.text] = t.parent ? t.parent->text : std::string("object");
  }
  // Parents that are used but never declared themselves are known types too
  // (common in published domains); the checker decides whether to warn.
  for (const auto& t : domain.types) {
    if (t.parent && t.parent->text != "object" && !parent_.count(t.parent->text)) {
      parent_[t.parent->text] = "object";
    }
  }
}

bool TypeHierarchy::isKnown(std::string_view type) const {
  return type == "object" || parent_.count(std::string(type)) > 0;
}

bool TypeHierarchy::isSubtypeOf(std::string_view type, std::string_view ancestor) const {
  if (ancestor == "object") return true;
  std::string cur(type);
  for (std::size_t steps = 0; steps <= parent_.size(); ++steps) {  // bounded: cuts cycles
    if (cur == ancestor) return true;
    auto it = parent_.find(cur);
    if (it == parent_.end()) return false;
    cur = it->second;
  }
  return false;
}

ObjectTable::ObjectTable(const Domain& domain, const Problem* problem) : hierarchy_(domain) {
  for (const auto& c : domain.constants) add(c);
  if (problem) {
    for (const auto& o : problem->objects) add(o);
  }
}

void ObjectTable::add(const TypedName& decl) {
  auto [it, inserted] = types_.try_emplace(decl.name.text);
  if (inserted) order_.push_back(decl.name.text);
  if (decl.types.empty()) {
    it->second.push_back("object");
  } else {
    for (const auto& t : decl.types) it->second.push_back(t.text);
  }
}

bool ObjectTable::contains(std::string_view object) const {
  return types_.count(std::string(object)) > 0;
}

const std::vector<std::string>* ObjectTable::typesOf(std::string_view object) const {
  auto it = types_.find(std::string(object));
  return it == types_.end() ? nullptr : &it->second;
}

bool ObjectTable::fits(std::string_view object, const std::vector<Name>& types) const {
  const auto* own = typesOf(object);
  if (!own) return false;
  if (types.empty()) return true;
  for (const auto& have : *own) {
    for (const auto& want : types) {
      if (hierarchy_.isSubtypeOf(have, want.text)) return true;
    }
  }
  return false;
}

std::vector<std::string> ObjectTable::objectsFitting(const std::vector<Name>& types) const {
  std::vector<std::string> out;
  for (const auto& o : order_) {
    if (fits(o, types)) out.push_back(o);
  }
  return out;
}

std::string typeListText(const std::vector<Name>& types) {
  if (types.empty()) return "object";
  if (types.size() == 1) return types[0].text;
  std::string s = "either";
  for (const auto& t : types) s += " " + t.text;
  return s;
}

}  // namespace tasp::pddl
