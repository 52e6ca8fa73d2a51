#pragma once
// core/pddl AST: PDDL domains and problems as a person wrote them.
//
// The AST is a faithful, lower-cased image of the source: nothing is grounded
// or normalised here (core/grounding does that), so the plan validator and
// the editors can work on exactly what the user wrote. Every node keeps its
// source range for diagnostics. Names are lower-cased at lexing because PDDL
// is case-insensitive.
//
// Supported: :strips :typing (with either) :negative-preconditions
// :disjunctive-preconditions :equality :existential-preconditions
// :universal-preconditions :quantified-preconditions :conditional-effects
// :adl :action-costs (total-cost, static cost functions), :constants.
// Not supported, reported as errors naming the construct: derived predicates,
// durative actions, numeric fluents beyond total-cost, object fluents,
// timed initial literals, preferences, constraints.

#include <optional>
#include <string>
#include <vector>

#include "tasp/common/diagnostics.hpp"

namespace tasp::pddl {

struct Name {
  std::string text;  // lower-cased
  SourceRange range;
};

// `?x ?y - (either a b)`: one TypedName per variable or object. An empty
// `types` means the implicit type `object`; more than one means `either`.
struct TypedName {
  Name name;
  std::vector<Name> types;
};

struct Term {
  bool isVariable = false;  // `?x` (text includes the '?') vs a constant/object
  Name name;
};

// A predicate or function application: `(on ?x b)`, `(road-length ?a ?b)`.
struct Atom {
  Name predicate;
  std::vector<Term> args;
  SourceRange range;
};

enum class FormulaKind { True, Atom, Equals, Not, And, Or, Imply, Exists, Forall };

struct Formula {
  FormulaKind kind = FormulaKind::True;
  Atom atom;                      // Atom; Equals uses atom.args[0..1] (predicate "=")
  std::vector<TypedName> vars;    // Exists, Forall
  std::vector<Formula> children;  // Not: 1, Imply: 2 (antecedent, consequent), And/Or: n,
                                  // Exists/Forall: 1 (body)
  SourceRange range;
};

// `(increase (total-cost) X)` where X is a number or a static function term.
struct CostExpr {
  bool isNumber = true;
  double number = 0;
  Atom function;
  SourceRange range;
};

enum class EffectKind { And, Add, Delete, Forall, When, IncreaseCost };

struct Effect {
  EffectKind kind = EffectKind::And;
  Atom atom;                     // Add, Delete
  std::vector<TypedName> vars;   // Forall
  Formula condition;             // When
  std::vector<Effect> children;  // And: n; Forall, When: 1
  CostExpr cost;                 // IncreaseCost
  SourceRange range;
};

struct TypeDecl {
  Name name;
  std::optional<Name> parent;  // absent: `object`
};

struct PredicateDecl {
  Name name;
  std::vector<TypedName> params;
  SourceRange range;
};

struct FunctionDecl {
  Name name;
  std::vector<TypedName> params;
  SourceRange range;
};

struct ActionDecl {
  Name name;
  std::vector<TypedName> params;
  Formula precondition;  // FormulaKind::True when absent
  Effect effect;         // empty And when absent
  SourceRange range;
};

struct Domain {
  std::string file;  // path as given, used in diagnostics
  Name name;
  std::vector<Name> requirements;  // e.g. ":typing"
  std::vector<TypeDecl> types;
  std::vector<TypedName> constants;
  std::vector<PredicateDecl> predicates;
  std::vector<FunctionDecl> functions;  // total-cost and static cost functions
  std::vector<ActionDecl> actions;
  SourceRange range;

  [[nodiscard]] bool usesActionCosts() const;
};

// `(= (road-length a b) 7)` in :init.
struct FunctionValue {
  Atom function;
  double value = 0;
  SourceRange range;
};

struct Problem {
  std::string file;
  Name name;
  Name domainName;
  std::vector<TypedName> objects;
  std::vector<Atom> init;
  std::vector<FunctionValue> initValues;
  Formula goal;
  bool hasMetric = false;  // `(:metric minimize (total-cost))`, the only metric supported
  SourceRange range;
};

}  // namespace tasp::pddl
