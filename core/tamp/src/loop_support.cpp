// Helpers of the TASP loop: texts, world comparisons, and what the domain
// says about the obstruction predicate.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "loop.hpp"
#include "tasp/skills/envelope_geometry.hpp"

namespace tasp::tamp::detail {

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::string fmt(double v) {
  std::ostringstream o;
  o.precision(4);
  o << v;
  return o.str();
}

std::string stepText(const GroundStep& s) {
  std::string t = "(" + s.action;
  for (const auto& a : s.args) t += " " + a;
  return t + ")";
}

std::string skillText(const std::string& skill, const std::vector<std::string>& args) {
  std::string t = skill + "(";
  for (std::size_t i = 0; i < args.size(); ++i) t += (i ? ", " : "") + args[i];
  return t + ")";
}

// What changed in the world between two states, in words.
std::vector<std::string> worldChanges(const scene::SceneState& a, const scene::SceneState& b,
                                      int robot) {
  std::vector<std::string> out;
  const scene::Scene& sc = a.scene();
  for (std::size_t r = 0; r < sc.robots.size(); ++r) {
    const auto& inst = sc.robots[r];
    const auto qa = a.configuration(static_cast<int>(r));
    const auto qb = b.configuration(static_cast<int>(r));
    if (inst.articulated) {
      for (std::size_t v = 0; v < qa.size(); ++v)
        if (std::abs(qa[v] - qb[v]) > 1e-6)
          out.push_back(inst.name + "." + inst.model->variables()[v].name + ": " + fmt(qa[v]) +
                        " -> " + fmt(qb[v]));
    } else if (static_cast<int>(r) == robot) {
      const auto pa = skills::basePoseOf(a, robot), pb = skills::basePoseOf(b, robot);
      if (std::hypot(pa.x - pb.x, pa.y - pb.y) > 1e-6 || std::abs(pa.yaw - pb.yaw) > 1e-6)
        out.push_back(inst.name + " base: (" + fmt(pa.x) + ", " + fmt(pa.y) + ", " + fmt(pa.yaw) +
                      ") -> (" + fmt(pb.x) + ", " + fmt(pb.y) + ", " + fmt(pb.yaw) + ")");
    }
  }
  for (std::size_t o = 0; o < sc.objects.size(); ++o) {
    const auto& aa = a.attachment(static_cast<int>(o));
    const auto& ab = b.attachment(static_cast<int>(o));
    const bool same = (!aa && !ab) || (aa && ab && aa->robot == ab->robot && aa->link == ab->link);
    if (same) continue;
    if (ab) {
      const auto& inst = sc.robots[static_cast<std::size_t>(ab->robot)];
      out.push_back(sc.objects[o].name + " attached to " + inst.name + "/" +
                    inst.model->links()[static_cast<std::size_t>(ab->link)].name);
    } else {
      const auto p = b.objectPose(static_cast<int>(o)).translation;
      out.push_back(sc.objects[o].name + " released at (" + fmt(p.x) + ", " + fmt(p.y) + ", " +
                    fmt(p.z) + ")");
    }
  }
  return out;
}

bool standsAsLearned(const std::string& fact, const scene::SceneState& here,
                     const scene::SceneState& learnedIn) {
  const auto g = parseGroundStep(fact);
  return g && g->args.size() == 2 && entityUnchanged(here, learnedIn, g->args[0]) &&
         entityUnchanged(here, learnedIn, g->args[1]);
}

bool entityUnchanged(const scene::SceneState& a, const scene::SceneState& b,
                     const std::string& name) {
  const scene::Scene& sc = a.scene();
  if (auto o = sc.findObject(name)) {
    const auto& aa = a.attachment(*o);
    const auto& ab = b.attachment(*o);
    if (aa.has_value() != ab.has_value()) return false;
    if (aa && (aa->robot != ab->robot || aa->link != ab->link)) return false;
    const scene::Transform pa = a.objectPose(*o), pb = b.objectPose(*o);
    return scene::norm(pa.translation - pb.translation) < 1e-9 &&
           scene::angleBetween(pa.rotation, pb.rotation) < 1e-9;
  }
  if (auto r = sc.findRobot(name)) {
    const auto qa = a.configuration(*r), qb = b.configuration(*r);
    for (std::size_t v = 0; v < qa.size() && v < qb.size(); ++v)
      if (std::abs(qa[v] - qb[v]) > 1e-9) return false;
    const scene::Transform pa = a.basePose(*r), pb = b.basePose(*r);
    return scene::norm(pa.translation - pb.translation) < 1e-9 &&
           scene::angleBetween(pa.rotation, pb.rotation) < 1e-9;
  }
  return true;  // locations, regions, end effectors' names: never move
}

namespace {

// Where `predicate` occurs in a formula: positively (+1), negatively (-1).
void polarities(const pddl::Formula& f, const std::string& predicate, int sign, bool& positive) {
  switch (f.kind) {
    case pddl::FormulaKind::Atom:
      if (f.atom.predicate.text == predicate && sign > 0) positive = true;
      return;
    case pddl::FormulaKind::Not: sign = -sign; break;
    case pddl::FormulaKind::Imply:
      if (!f.children.empty()) polarities(f.children[0], predicate, -sign, positive);
      if (f.children.size() > 1) polarities(f.children[1], predicate, sign, positive);
      return;
    default: break;
  }
  for (const pddl::Formula& c : f.children) polarities(c, predicate, sign, positive);
}

bool conditionMentions(const pddl::Effect& e, const std::string& predicate) {
  if (e.kind == pddl::EffectKind::When) {
    bool pos = false, neg = false;
    polarities(e.condition, predicate, 1, pos);
    polarities(e.condition, predicate, -1, neg);
    if (pos || neg) return true;
  }
  for (const pddl::Effect& c : e.children)
    if (conditionMentions(c, predicate)) return true;
  return false;
}

// True when facts of `predicate` only ever forbid: every precondition
// (and the goal) mentions it under a negation and no conditional effect tests it. Then a
// state with an extra such fact allows a subset of the actions, with the
// same effects, so a plan valid with the extra fact is valid without it.
bool onlyForbids(const pddl::Domain& d, const pddl::Problem& p, const std::string& predicate) {
  for (const pddl::ActionDecl& a : d.actions) {
    bool positive = false;
    polarities(a.precondition, predicate, 1, positive);
    if (positive || conditionMentions(a.effect, predicate)) return false;
  }
  bool positive = false;
  polarities(p.goal, predicate, 1, positive);
  return !positive;
}

// The deleting effects of `predicate` in an effect tree, with the types of
// the variables in scope (action parameters, forall variables).
void collectDeletes(const pddl::Effect& e, const std::string& predicate,
                    std::vector<pddl::TypedName> scope, ObstructionUse& out) {
  switch (e.kind) {
    case pddl::EffectKind::Delete: {
      if (e.atom.predicate.text != predicate || e.atom.args.empty()) return;
      const pddl::Term& t = e.atom.args[0];
      if (!t.isVariable) {
        out.deletedConstants.push_back(t.name.text);
        return;
      }
      for (auto it = scope.rbegin(); it != scope.rend(); ++it)
        if (it->name.text == t.name.text) {
          out.deletedTypes.push_back(it->types);
          return;
        }
      out.deletedTypes.push_back({});  // unknown variable: assume `object`
      return;
    }
    case pddl::EffectKind::Forall: scope.insert(scope.end(), e.vars.begin(), e.vars.end()); break;
    default: break;
  }
  for (const pddl::Effect& c : e.children) collectDeletes(c, predicate, scope, out);
}

}  // namespace

bool ObstructionUse::removable(const std::string& object) const {
  if (std::find(deletedConstants.begin(), deletedConstants.end(), object) != deletedConstants.end())
    return true;
  for (const auto& types : deletedTypes)
    if (objects && objects->fits(object, types)) return true;
  return false;
}

ObstructionUse analyseObstruction(const pddl::Domain& domain, const pddl::Problem& problem,
                                  const pddl::ObjectTable& objects, const std::string& predicate) {
  ObstructionUse u;
  u.domain = &domain;
  u.objects = &objects;
  u.predicate = predicate;
  u.onlyForbids = onlyForbids(domain, problem, predicate);
  for (const pddl::ActionDecl& a : domain.actions) collectDeletes(a.effect, predicate, a.params, u);
  return u;
}

}  // namespace tasp::tamp::detail
