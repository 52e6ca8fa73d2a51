#pragma once
// core/pddl model: the type hierarchy and the object table of a domain and
// problem, shared by the checker, the validator and the grounder so that all
// three agree on what "object o has type t" means.

#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "tasp/pddl/ast.hpp"

namespace tasp::pddl {

class TypeHierarchy {
 public:
  TypeHierarchy() = default;
  explicit TypeHierarchy(const Domain& domain);

  [[nodiscard]] bool isKnown(std::string_view type) const;
  // Reflexive; every type is a subtype of `object`. Cycles are cut (the
  // checker reports them).
  [[nodiscard]] bool isSubtypeOf(std::string_view type, std::string_view ancestor) const;

 private:
  std::unordered_map<std::string, std::string> parent_;  // type -> parent
};

class ObjectTable {
 public:
  ObjectTable() = default;
  // Constants of the domain and, when given, objects of the problem.
  ObjectTable(const Domain& domain, const Problem* problem);

  [[nodiscard]] bool contains(std::string_view object) const;
  // Declared types of an object (one, or several for `either`).
  [[nodiscard]] const std::vector<std::string>* typesOf(std::string_view object) const;
  // Whether `object` fits a parameter typed `types` (empty: object; several: either).
  [[nodiscard]] bool fits(std::string_view object, const std::vector<Name>& types) const;
  // All objects fitting `types`, in declaration order.
  [[nodiscard]] std::vector<std::string> objectsFitting(const std::vector<Name>& types) const;
  [[nodiscard]] const std::vector<std::string>& all() const { return order_; }
  [[nodiscard]] const TypeHierarchy& types() const { return hierarchy_; }

 private:
  void add(const TypedName& decl);
  TypeHierarchy hierarchy_;
  std::unordered_map<std::string, std::vector<std::string>> types_;
  std::vector<std::string> order_;
};

// `either a b` / `a` / `object` for messages.
std::string typeListText(const std::vector<Name>& types);

}  // namespace tasp::pddl
