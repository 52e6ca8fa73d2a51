// The verifier: replays a refined plan on a fresh world and applies every
// check of verify.hpp. The rules are documented in docs/plan-format.md
// ("Verification"), the collision rule in docs/tasp-plan.md ("Collision
// semantics"), envelopes in docs/project-format.md.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <set>

#include "envelope_semantics.hpp"
#include "tasp/collision/collision.hpp"
#include "tasp/validate/validator.hpp"
#include "tasp/verify/verify.hpp"

namespace tasp::verify {
namespace {

using detail::Arguments;
using detail::num;
using detail::Planar;
using scene::SceneState;
using scene::Transform;
using skills::SkillSpec;

// Tolerances. Numbers in a plan file are written exactly (shortest
// round-trip form), so these only absorb sums taken in another order.
constexpr double kValueTolerance = 1e-9;    // rad or m: continuity, limits, furniture values
constexpr double kTimeTolerance = 1e-6;     // s: action start/end, plan duration
constexpr double kVelocitySlack = 1e-9;     // relative: velocity limits
constexpr double kGraspPosition = 0.01;     // m: the tool at a grasp (envelope default)
constexpr double kGraspOrientation = 0.05;  // rad
constexpr double kDefaultPlacementTolerance = 0.005;  // m (planner.placement_tolerance)
constexpr double kProbeDepth = 1.0;                   // m below a released object
constexpr std::size_t kMaxStepsPerMove = 100000;      // states between two waypoints
constexpr std::size_t kMaxStates = 5000000;           // collision queries for one plan

// The skill classes the verifier knows how to check (docs/plan-format.md,
// "Segments per class"). A class a program registered itself is one the
// verifier cannot vouch for.
enum class Kind { Navigation, Motion, Playback, BlackBox, Unknown };

Kind kindOf(const SkillSpec& spec) {
  if (spec.skillClass == "navigation") return Kind::Navigation;
  if (spec.skillClass == "motion") return Kind::Motion;
  if (spec.skillClass == "playback") return Kind::Playback;
  if (spec.skillClass == "black_box") return Kind::BlackBox;
  return Kind::Unknown;
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string quoted(const std::string& s) { return "`" + s + "`"; }

std::string listText(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s.empty() ? "none" : s;
}

// A segment with its names resolved against the scene.
struct Resolved {
  bool ok = false;
  const scene::JointGroup* group = nullptr;
  std::vector<int> variables;  // arm segments: robot variables, one per column
  std::vector<int> contactObjects, contactRobots;
  struct Furniture {
    int robot = -1, variable = -1;
    double from = 0, to = 0;
    std::string name;  // "d1.hinge"
  };
  std::vector<Furniture> furniture;
};

class Verifier {
 public:
  Verifier(const project::LoadedProject& lp, const PlanDocument& plan, const VerifyOptions& options,
           VerifyResult& out)
      : lp_(lp),
        project_(*lp.project),
        scene_(*lp.scene),
        plan_(plan),
        options_(options),
        out_(out),
        world_(lp.scene, exactGeometry()),
        state_(lp.scene) {
    resolution_ = options.resolution > 0 ? options.resolution : project_.planner.resolution;
    if (!(resolution_ > 0) || !std::isfinite(resolution_)) resolution_ = 0.02;
    out_.resolution = resolution_;
  }

  void run() {
    if (!checkRobot()) return;
    initialState();
    if (stop_) return;
    replaySymbolic();
    double clock = 0;
    for (std::size_t k = 0; k < plan_.actions.size() && !stop_; ++k) {
      if (budgetExhausted()) return;
      report(options_.progress,
             ProgressEvent{"verify.action",
                           "action " + std::to_string(k + 1) + " " + textOf(plan_.actions[k]),
                           {{"action", static_cast<double>(k + 1)}}});
      verifyAction(static_cast<int>(k), clock);
    }
    if (stop_) return;
    if (std::abs(plan_.duration - clock) > kTimeTolerance * std::max(1.0, clock))
      fail(Check::Times, -1, -1, -1, "duration",
           "the plan's duration is " + num(plan_.duration) + " s but its actions last " +
               num(clock) + " s");
    if (stop_) return;
    if (symbolic_.failedStep) return;  // reported at that step
    if (!symbolic_.goalReached)
      fail(Check::Goal, -1, -1, -1, "",
           symbolic_.reason.empty() ? std::string("the goal does not hold") : symbolic_.reason);
  }

 private:
  // ------------------------------------------------------------ failures
  void fail(Check check, int action, int segment, int waypoint, std::string path,
            std::string message, double fraction = 0,
            std::vector<std::pair<std::string, std::string>> contacts = {}) {
    if (stop_) return;
    Failure f;
    f.check = check;
    f.action = action;
    f.segment = segment;
    f.waypoint = waypoint;
    f.fraction = fraction;
    if (action >= 0) f.actionText = textOf(plan_.actions[static_cast<std::size_t>(action)]);
    f.path = path.empty() ? locationPath(action, segment, waypoint) : std::move(path);
    f.message = std::move(message);
    f.contacts = std::move(contacts);
    out_.failures.push_back(std::move(f));
    if (options_.maxFailures > 0 && out_.failures.size() >= options_.maxFailures) stop_ = true;
  }

  static std::string locationPath(int action, int segment, int waypoint) {
    if (action < 0) return "";
    std::string p = "actions[" + std::to_string(action) + "]";
    if (segment < 0) return p;
    p += ".segments[" + std::to_string(segment) + "]";
    if (waypoint < 0) return p;
    return p + ".waypoints[" + std::to_string(waypoint) + "]";
  }
  static std::string segmentPath(int action, int segment, const std::string& field) {
    return locationPath(action, segment, -1) + "." + field;
  }

  bool budgetExhausted() {
    const StopReason r = options_.budget.exhausted();
    if (r == StopReason::None) return false;
    out_.stopped = r;
    stop_ = true;
    return true;
  }

  static std::string textOf(const PlanAction& a) {
    std::string t = "(" + a.action;
    for (const auto& x : a.args) t += " " + x;
    return t + ")";
  }

  // -------------------------------------------------------------- set-up
  bool checkRobot() {
    if (plan_.robot != project_.robot)
      fail(Check::Names, -1, -1, -1, "robot",
           "the plan is for robot " + quoted(plan_.robot) + ", the project's robot is " +
               quoted(project_.robot));
    const auto r = scene_.findRobot(project_.robot);
    if (!r || scene_.robots[static_cast<std::size_t>(*r)].articulated) {
      fail(Check::Names, -1, -1, -1, "robot",
           "the project's robot " + quoted(project_.robot) + " is not a robot of the scene");
      return false;
    }
    robot_ = *r;
    return !stop_;
  }

  // Rule 5: the world the plan starts in must itself be free of collisions.
  void initialState() {
    ++out_.statesChecked;
    const auto r = world_.checkStatic(state_);
    if (r.collision)
      fail(Check::Collision, -1, -1, -1, "", "the initial state collides: " + r.describe(), 0,
           pairsOf(r));
  }

  static std::vector<std::pair<std::string, std::string>> pairsOf(
      const collision::CollisionReport& r) {
    std::vector<std::pair<std::string, std::string>> out;
    for (const auto& c : r.contacts) out.emplace_back(c.firstName, c.secondName);
    return out;
  }

  void replaySymbolic() {
    validate::Plan vp;
    for (const auto& a : plan_.actions) {
      validate::PlanStep step;
      step.action = lower(a.action);
      for (const auto& x : a.args) step.args.push_back(lower(x));
      vp.steps.push_back(std::move(step));
    }
    symbolic_ = validate::validatePlan(*lp_.domain, *lp_.problem, vp, &symbolicStates_);
  }

  // ----------------------------------------------------------- per action
  void verifyAction(int k, double& clock) {
    const PlanAction& a = plan_.actions[static_cast<std::size_t>(k)];
    const SkillSpec* spec = project_.findSkillForAction(lower(a.action));
    std::vector<Resolved> segs;
    const bool named = checkActionNames(k, a, spec, segs);
    if (stop_) return;
    checkSymbolic(k, a);
    if (stop_) return;
    if (!named) {
      followPlan(a, segs);  // the world as the plan says, for the actions after it
      advanceClock(k, a, clock);
      return;
    }
    if (!spec) {
      advanceClock(k, a, clock);
      return;
    }
    const Arguments args(*spec, a.args);
    const scene::EndEffector* ee = endEffectorOf(*spec, args);
    checkInitiation(k, *spec, args, ee);
    if (stop_) return;

    // Where the skill's effect (attach, detach) happens: after the first
    // skill segment of a motion skill (between approach and retreat), after
    // the skill segment of a playback or black-box skill.
    int skillSegments = 0;
    std::optional<SceneState> endOfSkill;
    for (std::size_t i = 0; i < a.segments.size() && !stop_; ++i) {
      const PlanSegment& seg = a.segments[i];
      Resolved& res = segs[i];
      const bool isSkill = seg.kind == "skill";
      const bool blackBox = isSkill && kindOf(*spec) == Kind::BlackBox;
      const int si = static_cast<int>(i);
      checkEffects(k, si, seg, res, *spec, args);
      checkContactBodies(k, si, seg, res, *spec, args);
      checkContinuity(k, si, seg, res);
      if (stop_) return;
      if (isSkill && skillSegments == 0 && spec->initiation.endEffector &&
          (kindOf(*spec) == Kind::Playback || kindOf(*spec) == Kind::BlackBox))
        checkEndEffectorInitiation(k, si, seg, res, *spec, args, ee);
      if (checkTimes(k, si, seg)) {
        checkJointLimits(k, si, seg, res);
        if (!blackBox) checkVelocity(k, si, seg, res);
      }
      if (stop_) return;
      if (blackBox)
        checkBlackBoxStart(k, si, seg, res);
      else
        checkMotion(k, si, seg, res);
      if (isSkill && kindOf(*spec) == Kind::Playback && skillSegments == 0)
        checkPlaybackPath(k, si, seg, res, *spec, args, ee);
      if (stop_) return;
      moveAlong(seg, res);
      if (isSkill) {
        ++skillSegments;
        if (skillSegments == 1) applyEffect(k, si, *spec, args, ee);
        if (blackBox) checkBlackBoxEnd(k, si, seg, res);
        endOfSkill = state_;
      }
      ++out_.segmentsChecked;
    }
    if (stop_) return;
    advanceClock(k, a, clock);
    if (stop_) return;
    checkTermination(k, *spec, args, ee, endOfSkill);
    if (stop_) return;
    checkReleased(k, a, *spec, args);
  }

  void advanceClock(int k, const PlanAction& a, double& clock) {
    double duration = 0;
    for (const auto& s : a.segments)
      if (!s.times.empty()) duration += s.times.back();
    const double tol = kTimeTolerance * std::max(1.0, clock + duration);
    if (std::abs(a.start - clock) > tol)
      fail(Check::Times, k, -1, -1, locationPath(k, -1, -1) + ".start",
           "the action starts at " + num(a.start) + " s, but the action before ends at " +
               num(clock) + " s");
    else if (std::abs(a.end - (clock + duration)) > tol)
      fail(Check::Times, k, -1, -1, locationPath(k, -1, -1) + ".end",
           "the action ends at " + num(a.end) + " s, but its segments end at " +
               num(clock + duration) + " s");
    clock += duration;
  }

  // ------------------------------------------------------------- names
  // The action fits the project: its skill and class, its arguments, each
  // segment's robot, group, variables, contact bodies and furniture, and the
  // segments a skill of its class has.
  bool checkActionNames(int k, const PlanAction& a, const SkillSpec* spec,
                        std::vector<Resolved>& segs) {
    const std::string at = locationPath(k, -1, -1);
    bool ok = true;
    auto bad = [&](const std::string& path, std::string message) {
      fail(Check::Names, k, -1, -1, path, std::move(message));
      ok = false;
    };
    if (a.index != 0 && a.index != k + 1)
      bad(at + ".index",
          "the action's index is " + std::to_string(a.index) + ", not " + std::to_string(k + 1));
    if (!a.text.empty() && a.text != textOf(a))
      bad(at + ".text", "the text " + quoted(a.text) + " is not the action " + textOf(a));
    if (!spec) {
      if (!a.skill.empty())
        bad(at + ".skill", "the project has no skill for action " + quoted(a.action) +
                               " (the plan names " + quoted(a.skill) + ")");
      if (!a.className.empty() && a.className != "symbolic")
        bad(at + ".class",
            "an action without a skill has class `symbolic`, not " + quoted(a.className));
      if (!a.segments.empty()) bad(at + ".segments", "an action without a skill has no motion");
    } else {
      if (a.skill != spec->name)
        bad(at + ".skill", "the project's skill for " + quoted(a.action) + " is " +
                               quoted(spec->name) + ", not " + quoted(a.skill));
      if (!a.className.empty() && a.className != spec->skillClass)
        bad(at + ".class", "skill " + quoted(spec->name) + " is of class " +
                               quoted(spec->skillClass) + ", not " + quoted(a.className));
      if (kindOf(*spec) == Kind::Unknown)
        bad(at + ".class", "skill " + quoted(spec->name) + " is of class " +
                               quoted(spec->skillClass) +
                               ", which the verifier does not know (it checks navigation, motion, "
                               "playback and black_box skills)");
      if (a.args.size() != spec->parameters.size())
        bad(at + ".args", "skill " + quoted(spec->name) + " takes " +
                              std::to_string(spec->parameters.size()) + " arguments, not " +
                              std::to_string(a.args.size()));
      if (ok) ok = checkSegmentKinds(k, a, *spec);
    }
    segs.resize(a.segments.size());
    for (std::size_t i = 0; i < a.segments.size(); ++i)
      if (!resolveSegment(k, static_cast<int>(i), a.segments[i], segs[i])) ok = false;
    return ok;
  }

  // Head segments, then skill segments, then tail segments, as the class
  // has them (docs/plan-format.md, "Segments per class").
  bool checkSegmentKinds(int k, const PlanAction& a, const SkillSpec& spec) {
    int heads = 0, skillsSeen = 0, tails = 0, order = 0;
    for (std::size_t i = 0; i < a.segments.size(); ++i) {
      const std::string& kind = a.segments[i].kind;
      const int rank = kind == "head" ? 0 : kind == "skill" ? 1 : 2;
      if (rank < order) {
        fail(Check::Names, k, static_cast<int>(i), -1, segmentPath(k, static_cast<int>(i), "kind"),
             "a " + kind + " segment after a " + (order == 1 ? "skill" : "tail") +
                 " segment: segments go head, skill, tail");
        return false;
      }
      order = rank;
      (rank == 0 ? heads : rank == 1 ? skillsSeen : tails)++;
      if (kindOf(spec) == Kind::Navigation && !a.segments[i].base) {
        fail(Check::Names, k, static_cast<int>(i), -1, segmentPath(k, static_cast<int>(i), "base"),
             "a navigation skill moves the base only");
        return false;
      }
      if (kindOf(spec) != Kind::Navigation && a.segments[i].base) {
        fail(Check::Names, k, static_cast<int>(i), -1, segmentPath(k, static_cast<int>(i), "base"),
             "a " + spec.skillClass + " skill does not move the base");
        return false;
      }
    }
    std::string want;
    if (kindOf(spec) == Kind::Navigation && (skillsSeen != 0 || tails != 0 || heads == 0))
      want = "head segments (the base path) only";
    if (kindOf(spec) == Kind::Motion && skillsSeen != 2)
      want = "two skill segments (to the contact and away from it)";
    if ((kindOf(spec) == Kind::Playback || kindOf(spec) == Kind::BlackBox) && skillsSeen != 1)
      want = "one skill segment";
    if (want.empty()) return true;
    fail(Check::Names, k, -1, -1, locationPath(k, -1, -1) + ".segments",
         "a " + spec.skillClass + " skill has " + want + ", this action has " +
             std::to_string(heads) + " head, " + std::to_string(skillsSeen) + " skill and " +
             std::to_string(tails) + " tail segments");
    return false;
  }

  bool resolveSegment(int k, int i, const PlanSegment& seg, Resolved& res) {
    bool ok = true;
    auto bad = [&](const std::string& field, std::string message) {
      fail(Check::Names, k, i, -1, segmentPath(k, i, field), std::move(message));
      ok = false;
    };
    const auto& inst = scene_.robots[static_cast<std::size_t>(robot_)];
    if (seg.robot != inst.name) {
      bad("robot",
          "the segment moves " + quoted(seg.robot) + ", not the plan's robot " + quoted(inst.name));
      return false;
    }
    res.group = inst.findGroup(seg.group);
    if (!res.group && seg.group.empty() && seg.variables.empty() && !seg.base) {
      // A black box of a robot without an end effector's group: it holds
      // no configuration of its own.
    } else if (!res.group) {
      bad("group", "robot " + quoted(inst.name) + " has no group " + quoted(seg.group));
    } else if (seg.base != res.group->base) {
      bad("base", seg.base
                      ? "a base segment of group " + quoted(seg.group) + ", which is not the base"
                      : "group " + quoted(seg.group) +
                            " is the base: its segments are "
                            "base segments");
    }
    if (seg.base) {
      if (!inst.mobile) bad("base", "robot " + quoted(inst.name) + " is not mobile");
      static const std::vector<std::string> kBase{"base_x", "base_y", "base_yaw"};
      if (seg.variables != kBase)
        bad("variables", "a base segment's variables are base_x, base_y, base_yaw");
    } else {
      for (std::size_t v = 0; v < seg.variables.size(); ++v) {
        const auto var = inst.model->findVariable(seg.variables[v]);
        if (!var) {
          bad("variables[" + std::to_string(v) + "]",
              "robot " + quoted(inst.name) + " has no variable " + quoted(seg.variables[v]));
          continue;
        }
        if (res.group && std::find(res.group->variables.begin(), res.group->variables.end(),
                                   *var) == res.group->variables.end())
          bad("variables[" + std::to_string(v) + "]",
              quoted(seg.variables[v]) + " is not a variable of group " + quoted(seg.group));
        if (std::find(res.variables.begin(), res.variables.end(), *var) != res.variables.end())
          bad("variables[" + std::to_string(v) + "]",
              quoted(seg.variables[v]) + " is listed twice");
        res.variables.push_back(*var);
      }
    }
    const char* objectsKey = plan_.version >= 2 ? "contact_objects" : "ignored_objects";
    const char* robotsKey = plan_.version >= 2 ? "contact_robots" : "ignored_robots";
    for (std::size_t c = 0; c < seg.contactObjects.size(); ++c) {
      const auto o = scene_.findObject(seg.contactObjects[c]);
      if (!o)
        bad(std::string(objectsKey) + "[" + std::to_string(c) + "]",
            quoted(seg.contactObjects[c]) + " is not an object of the scene");
      else
        res.contactObjects.push_back(*o);
    }
    for (std::size_t c = 0; c < seg.contactRobots.size(); ++c) {
      const auto r = scene_.findRobot(seg.contactRobots[c]);
      if (!r)
        bad(std::string(robotsKey) + "[" + std::to_string(c) + "]",
            quoted(seg.contactRobots[c]) + " is not a robot or furniture of the scene");
      else
        res.contactRobots.push_back(*r);
    }
    for (std::size_t f = 0; f < seg.furniture.size(); ++f) {
      const auto& m = seg.furniture[f];
      const std::string field = "furniture[" + std::to_string(f) + "]";
      const auto r = scene_.findRobot(m.furniture);
      if (!r || !scene_.robots[static_cast<std::size_t>(*r)].articulated) {
        bad(field + ".furniture", quoted(m.furniture) + " is not furniture of the scene");
        continue;
      }
      const auto v = scene_.robots[static_cast<std::size_t>(*r)].model->findVariable(m.joint);
      if (!v) {
        bad(field + ".joint",
            "furniture " + quoted(m.furniture) + " has no joint " + quoted(m.joint));
        continue;
      }
      for (const auto& other : res.furniture)
        if (other.robot == *r && other.variable == *v)
          bad(field, quoted(m.furniture + "." + m.joint) + " is listed twice");
      res.furniture.push_back({*r, *v, m.from, m.to, m.furniture + "." + m.joint});
    }
    res.ok = ok;
    return ok;
  }

  // Moves the world to where the plan says a segment ends (after a failure
  // that keeps its checks from running).
  void followPlan(const PlanAction& a, const std::vector<Resolved>& segs) {
    for (std::size_t i = 0; i < a.segments.size(); ++i)
      if (segs[i].ok) moveAlong(a.segments[i], segs[i]);
  }

  // ------------------------------------------------------------ symbolic
  void checkSymbolic(int k, const PlanAction& a) {
    const auto uk = static_cast<std::size_t>(k);
    if (symbolic_.failedStep && *symbolic_.failedStep == uk) {
      fail(Check::Symbolic, k, -1, -1, "", symbolic_.reason);
      return;
    }
    if (symbolic_.failedStep && *symbolic_.failedStep < uk) return;
    if (uk + 1 >= symbolicStates_.size()) return;
    // The states the plan claims are the replayed ones, plus facts the
    // planner learned (the replay is on the problem as written).
    auto compare = [&](const std::vector<std::string>& claimed,
                       const std::vector<std::string>& replayed, const char* field) {
      if (claimed.empty() && !replayed.empty()) return;  // not claimed
      const std::set<std::string> c(claimed.begin(), claimed.end());
      const std::set<std::string> learned(plan_.learnedFacts.begin(), plan_.learnedFacts.end());
      for (const auto& atom : replayed)
        if (!c.count(atom)) {
          fail(Check::Symbolic, k, -1, -1, locationPath(k, -1, -1) + "." + field,
               std::string(field) + " lacks " + atom + ", which holds");
          return;
        }
      const std::set<std::string> r(replayed.begin(), replayed.end());
      for (const auto& atom : claimed)
        if (!r.count(atom) && !learned.count(atom)) {
          fail(Check::Symbolic, k, -1, -1, locationPath(k, -1, -1) + "." + field,
               std::string(field) + " lists " + atom +
                   ", which does not hold and is not a learned fact");
          return;
        }
    };
    compare(a.stateBefore, symbolicStates_[uk], "state_before");
    compare(a.stateAfter, symbolicStates_[uk + 1], "state_after");
  }

  // --------------------------------------------------------- envelopes
  // The end effector a skill acts with: the one its initiation envelope
  // names (a parameter resolves to the bound end effector), else the
  // robot's first.
  const scene::EndEffector* endEffectorOf(const SkillSpec& spec, const Arguments& args) const {
    const auto& inst = scene_.robots[static_cast<std::size_t>(robot_)];
    if (spec.initiation.endEffector)
      return inst.findEndEffector(args.resolve(spec.initiation.endEffector->endEffector));
    if (spec.termination.endEffector)
      return inst.findEndEffector(args.resolve(spec.termination.endEffector->endEffector));
    return inst.endEffectors.empty() ? nullptr : &inst.endEffectors.front();
  }

  bool holdsAnything(const SceneState& w) const {
    for (std::size_t o = 0; o < scene_.objects.size(); ++o) {
      const auto& at = w.attachment(static_cast<int>(o));
      if (at && at->robot == robot_) return true;
    }
    return false;
  }

  // Whether object `o` is held by end effector `ee` (attached to its link
  // or a link welded to it).
  bool heldBy(const SceneState& w, int o, const scene::EndEffector* ee) const {
    const auto& at = w.attachment(o);
    if (!at || at->robot != robot_) return false;
    if (!ee) return true;
    const auto& links = scene_.robots[static_cast<std::size_t>(robot_)].model->links();
    return links[static_cast<std::size_t>(at->link)].rigidBody ==
           links[static_cast<std::size_t>(ee->link)].rigidBody;
  }

  std::string heldText(const SceneState& w) const {
    std::vector<std::string> held;
    for (std::size_t o = 0; o < scene_.objects.size(); ++o) {
      const auto& at = w.attachment(static_cast<int>(o));
      if (at && at->robot == robot_) held.push_back(scene_.objects[o].name);
    }
    return listText(held);
  }

  // λ(I) at the action's start: base envelope, holding, hand empty.
  void checkInitiation(int k, const SkillSpec& spec, const Arguments& args,
                       const scene::EndEffector* ee) {
    const auto& init = spec.initiation;
    if (init.base) checkBase(k, -1, *init.base, args, "initiation", Check::Initiation);
    if (stop_) return;
    if (!init.holding.empty()) {
      const std::string name = args[init.holding];
      const auto o = scene_.findObject(name);
      if (!o || !heldBy(state_, *o, ee))
        fail(Check::Initiation, k, -1, -1, "",
             spec.name + " needs " + quoted(name) + " in the hand" +
                 (ee ? " " + quoted(ee->name) : std::string()) + "; the robot holds " +
                 heldText(state_));
    }
    if (init.handEmpty && holdsAnything(state_))
      fail(Check::Initiation, k, -1, -1, "",
           spec.name + " needs an empty hand; the robot holds " + heldText(state_));
  }

  void checkBase(int k, int segment, const skills::BaseEnvelope& env, const Arguments& args,
                 const char* which, Check check) {
    const std::string entity = args[env.relativeTo];
    const auto pose = detail::entityPose(state_, entity);
    if (!pose) {
      fail(check, k, segment, -1, "",
           std::string("the ") + which + " base envelope is relative to " + quoted(entity) +
               ", which is not in the scene");
      return;
    }
    const scene::Region* region = nullptr;
    if (!env.within.empty()) {
      region = scene_.findRegion(args[env.within]);
      if (!region) {
        fail(check, k, segment, -1, "",
             std::string("the ") + which + " base envelope must lie within " +
                 quoted(args[env.within]) + ", which is not a region of the scene");
        return;
      }
    }
    const Planar base = detail::planarOf(state_.basePose(robot_));
    std::string why;
    if (!detail::baseInEnvelope(env, *pose, region, base, why))
      fail(check, k, segment, -1, "",
           "the base (" + num(base.x) + ", " + num(base.y) + ", yaw " + num(base.yaw) +
               ") is outside the " + which + " base envelope relative to " + quoted(entity) + ": " +
               why);
  }

  // Where a world puts the segment's robot at waypoint `w`.
  void setWaypoint(SceneState& s, const PlanSegment& seg, const Resolved& res,
                   const std::vector<double>& q) const {
    if (seg.base) {
      const double z = s.basePose(robot_).translation.z;
      s.setBasePose(robot_, Transform::planar(q[0], q[1], q[2], z));
    } else {
      for (std::size_t v = 0; v < res.variables.size(); ++v)
        s.setVariable(robot_, res.variables[v], q[v]);
    }
  }

  // A playback's or black box's tool at the start of its skill segment.
  void checkEndEffectorInitiation(int k, int si, const PlanSegment& seg, const Resolved& res,
                                  const SkillSpec& spec, const Arguments& args,
                                  const scene::EndEffector* ee) {
    const auto& env = *spec.initiation.endEffector;
    SceneState s = state_;
    setWaypoint(s, seg, res, seg.waypoints.front());
    checkToolPose(k, si, 0, s, env, args, ee, "initiation", Check::Initiation);
  }

  void checkToolPose(int k, int si, int w, const SceneState& s,
                     const skills::EndEffectorEnvelope& env, const Arguments& args,
                     const scene::EndEffector* ee, const char* which, Check check) {
    if (!ee) {
      fail(check, k, si, w, "",
           "robot " + quoted(scene_.robots[static_cast<std::size_t>(robot_)].name) +
               " has no end effector " + quoted(args.resolve(env.endEffector)));
      return;
    }
    const std::string entity = args[env.relativeTo];
    const auto frame = detail::entityPose(s, entity);
    if (!frame) {
      fail(check, k, si, w, "", quoted(entity) + " is not in the scene");
      return;
    }
    const Transform tool = detail::toolPose(s, robot_, *ee);
    const auto nearest = detail::nearestPose(env.poses, *frame, tool);
    if (!nearest) {
      fail(check, k, si, w, "",
           std::string("the ") + which + " end-effector envelope has no poses");
      return;
    }
    if (!detail::within(nearest->error, env.positionTolerance, env.orientationTolerance))
      fail(check, k, si, w, "",
           "the tool " + quoted(ee->name) + " is " + num(nearest->error.position) + " m and " +
               num(nearest->error.orientation) + " rad from the nearest pose of the " + which +
               " end-effector envelope relative to " + quoted(entity) + " (tolerances " +
               num(env.positionTolerance) + " m, " + num(env.orientationTolerance) + " rad)");
  }

  // ------------------------------------------------------ contact bodies
  // The bodies a segment may name as contact bodies: in a skill segment,
  // the object the skill grasps or releases, the arguments it touches, and
  // for a playback skill the furniture it manipulates; none in a head or
  // tail segment.
  void allowedContacts(const PlanSegment& seg, const SkillSpec& spec, const Arguments& args,
                       std::vector<std::string>& objects, std::vector<std::string>& robots) const {
    if (seg.kind != "skill") return;
    auto add = [&](const std::string& parameter) {
      const std::string name = args[parameter];
      if (name.empty()) return;
      if (scene_.findObject(name)) objects.push_back(name);
      if (scene_.findRobot(name)) robots.push_back(name);
    };
    if (!spec.termination.attach.empty()) add(spec.termination.attach);
    if (!spec.termination.detach.empty()) add(spec.termination.detach);
    for (const auto& t : spec.touches) add(t);
    if (kindOf(spec) == Kind::Playback)
      for (const auto& f : spec.termination.furniture) add(f.furniture);
  }

  void checkContactBodies(int k, int si, const PlanSegment& seg, Resolved& res,
                          const SkillSpec& spec, const Arguments& args) {
    std::vector<std::string> objects, robots;
    allowedContacts(seg, spec, args, objects, robots);
    const char* objectsKey = plan_.version >= 2 ? "contact_objects" : "ignored_objects";
    const char* robotsKey = plan_.version >= 2 ? "contact_robots" : "ignored_robots";
    auto judge = [&](std::vector<int>& ids, const std::vector<std::string>& names,
                     const std::vector<std::string>& allowed, const char* key, bool robotsList) {
      std::vector<int> kept;
      for (std::size_t c = 0; c < names.size(); ++c) {
        const std::string& name = names[c];
        if (std::find(allowed.begin(), allowed.end(), name) != allowed.end()) {
          const auto id = robotsList ? scene_.findRobot(name) : scene_.findObject(name);
          if (id) kept.push_back(*id);
          continue;
        }
        std::string why;
        if (seg.kind != "skill")
          why = "a " + seg.kind + " segment has no contact bodies";
        else
          why = quoted(name) + " is not an argument " + spec.name +
                " grasps, releases, touches or manipulates (allowed: " + listText(allowed) + ")";
        fail(Check::ContactBodies, k, si, -1,
             segmentPath(k, si, std::string(key) + "[" + std::to_string(c) + "]"),
             quoted(name) + " is a contact body: " + why);
      }
      ids = std::move(kept);  // a refused contact body is checked like any other
    };
    judge(res.contactObjects, seg.contactObjects, objects, objectsKey, false);
    judge(res.contactRobots, seg.contactRobots, robots, robotsKey, true);
  }

  // --------------------------------------------------------------- effects
  // Furniture moves only where the skill says it does: in the skill
  // segment of a playback or black-box skill, for a joint of its
  // termination envelope's furniture changes.
  void checkEffects(int k, int si, const PlanSegment& seg, const Resolved& res,
                    const SkillSpec& spec, const Arguments& args) {
    for (std::size_t f = 0; f < res.furniture.size(); ++f) {
      const auto& m = res.furniture[f];
      const std::string path = segmentPath(k, si, "furniture[" + std::to_string(f) + "]");
      if (seg.kind != "skill" ||
          (kindOf(spec) != Kind::Playback && kindOf(spec) != Kind::BlackBox)) {
        fail(Check::Effects, k, si, -1, path,
             "the segment moves " + m.name +
                 ": only the skill segment of a playback or "
                 "black-box skill moves furniture");
        continue;
      }
      bool declared = false;
      for (const auto& c : spec.termination.furniture) {
        const std::string name = args[c.furniture];
        const auto r = scene_.findRobot(name);
        if (!r || *r != m.robot) continue;
        const auto v = scene_.robots[static_cast<std::size_t>(*r)].model->findVariable(c.joint);
        if (v && *v == m.variable) declared = true;
      }
      if (!declared)
        fail(Check::Effects, k, si, -1, path,
             "the segment moves " + m.name + ", which " + spec.name +
                 "'s termination envelope does not change");
    }
  }

  // ------------------------------------------------------------ continuity
  void checkContinuity(int k, int si, const PlanSegment& seg, const Resolved& res) {
    const auto& q0 = seg.waypoints.front();
    if (seg.base) {
      const Planar now = detail::planarOf(state_.basePose(robot_));
      const double d = std::max({std::abs(q0[0] - now.x), std::abs(q0[1] - now.y),
                                 std::abs(detail::wrap(q0[2] - now.yaw))});
      if (d > kValueTolerance)
        fail(Check::Continuity, k, si, 0, "",
             "the base path starts at (" + num(q0[0]) + ", " + num(q0[1]) + ", yaw " + num(q0[2]) +
                 "), the base is at (" + num(now.x) + ", " + num(now.y) + ", yaw " + num(now.yaw) +
                 ")");
    } else {
      const auto q = state_.configuration(robot_);
      const auto& vars = scene_.robots[static_cast<std::size_t>(robot_)].model->variables();
      for (std::size_t v = 0; v < res.variables.size(); ++v) {
        const double was = q[static_cast<std::size_t>(res.variables[v])];
        if (std::abs(q0[v] - was) > kValueTolerance) {
          fail(Check::Continuity, k, si, 0, "",
               quoted(vars[static_cast<std::size_t>(res.variables[v])].name) + " starts at " +
                   num(q0[v]) + ", the robot is at " + num(was));
          return;
        }
      }
    }
    for (std::size_t f = 0; f < res.furniture.size(); ++f) {
      const auto& m = res.furniture[f];
      const double was = state_.configuration(m.robot)[static_cast<std::size_t>(m.variable)];
      if (std::abs(m.from - was) > kValueTolerance)
        fail(Check::Continuity, k, si, -1,
             segmentPath(k, si, "furniture[" + std::to_string(f) + "].from"),
             m.name + " moves from " + num(m.from) + ", it is at " + num(was));
    }
  }

  // ----------------------------------------------------------------- times
  bool checkTimes(int k, int si, const PlanSegment& seg) {
    if (std::abs(seg.times.front()) > kValueTolerance) {
      fail(Check::Times, k, si, 0, segmentPath(k, si, "times[0]"),
           "a segment's times start at 0, not " + num(seg.times.front()));
      return false;
    }
    for (std::size_t w = 1; w < seg.times.size(); ++w)
      if (!(seg.times[w] > seg.times[w - 1])) {
        fail(Check::Times, k, si, static_cast<int>(w),
             segmentPath(k, si, "times[" + std::to_string(w) + "]"),
             "time " + num(seg.times[w]) + " s does not come after " + num(seg.times[w - 1]) +
                 " s: times must increase strictly");
        return false;
      }
    return true;
  }

  // ---------------------------------------------------------------- limits
  void checkJointLimits(int k, int si, const PlanSegment& seg, const Resolved& res) {
    const auto& vars = scene_.robots[static_cast<std::size_t>(robot_)].model->variables();
    if (!seg.base)
      for (std::size_t w = 0; w < seg.waypoints.size(); ++w)
        for (std::size_t v = 0; v < res.variables.size(); ++v) {
          const auto& var = vars[static_cast<std::size_t>(res.variables[v])];
          const double x = seg.waypoints[w][v];
          if (var.continuous) continue;
          if (x < var.lower - kValueTolerance || x > var.upper + kValueTolerance) {
            fail(Check::JointLimits, k, si, static_cast<int>(w), "",
                 quoted(var.name) + " is " + num(x) + ", beyond its limits [" + num(var.lower) +
                     ", " + num(var.upper) + "]");
            return;
          }
        }
    for (std::size_t f = 0; f < res.furniture.size(); ++f) {
      const auto& m = res.furniture[f];
      const auto& var = scene_.robots[static_cast<std::size_t>(m.robot)]
                            .model->variables()[static_cast<std::size_t>(m.variable)];
      if (var.continuous) continue;
      for (double x : {m.from, m.to})
        if (x < var.lower - kValueTolerance || x > var.upper + kValueTolerance) {
          fail(Check::JointLimits, k, si, -1,
               segmentPath(k, si, "furniture[" + std::to_string(f) + "]"),
               m.name + " goes to " + num(x) + ", beyond its limits [" + num(var.lower) + ", " +
                   num(var.upper) + "]");
          return;
        }
    }
  }

  // No variable faster than the URDF's velocity limit between two
  // waypoints (straight lines in joint space, timed). Variables without a
  // limit, the base and furniture are not limited: neither the scene nor
  // the project gives limits for them.
  void checkVelocity(int k, int si, const PlanSegment& seg, const Resolved& res) {
    if (seg.base) return;
    const auto& vars = scene_.robots[static_cast<std::size_t>(robot_)].model->variables();
    for (std::size_t w = 0; w + 1 < seg.waypoints.size(); ++w) {
      const double dt = seg.times[w + 1] - seg.times[w];
      for (std::size_t v = 0; v < res.variables.size(); ++v) {
        const auto& var = vars[static_cast<std::size_t>(res.variables[v])];
        if (!(var.maxVelocity > 0)) continue;
        const double speed = std::abs(seg.waypoints[w + 1][v] - seg.waypoints[w][v]) / dt;
        if (speed > var.maxVelocity * (1 + kVelocitySlack)) {
          fail(Check::VelocityLimits, k, si, static_cast<int>(w), "",
               quoted(var.name) + " moves at " + num(speed) + " between waypoints " +
                   std::to_string(w + 1) + " and " + std::to_string(w + 2) +
                   ", faster than its limit " + num(var.maxVelocity));
          return;
        }
      }
    }
  }

  // ------------------------------------------------------------ collisions
  collision::CollisionQuery queryFor(const Resolved& res, bool furnitureMoves) const {
    collision::CollisionQuery q;
    q.allContacts = true;
    q.maxContacts = 8;
    q.contactObjects = res.contactObjects;
    q.contactRobots = res.contactRobots;
    if (furnitureMoves)
      for (const auto& m : res.furniture) {
        if (m.from == m.to) continue;
        auto it = std::find_if(q.movingFurniture.begin(), q.movingFurniture.end(),
                               [&](const auto& x) { return x.robot == m.robot; });
        if (it == q.movingFurniture.end()) {
          q.movingFurniture.push_back({m.robot, {}});
          it = q.movingFurniture.end() - 1;
        }
        it->variables.push_back(m.variable);
      }
    return q;
  }

  bool collides(int k, int si, int w, double fraction, const SceneState& s,
                const collision::CollisionQuery& q, const std::string& what) {
    if (out_.statesChecked >= kMaxStates) {
      // Bounded time: a plan this long is refused, not checked for hours.
      fail(Check::Collision, k, si, w, "",
           "the plan needs more than " + std::to_string(kMaxStates) +
               " collision-checked states at resolution " + num(resolution_) +
               "; the verifier stops here",
           fraction);
      stop_ = true;
      return true;
    }
    ++out_.statesChecked;
    const auto r = world_.check(s, q);
    if (!r.collision) return false;
    fail(Check::Collision, k, si, w, "", what + " collides: " + r.describe(), fraction, pairsOf(r));
    return true;
  }

  // The state at parameter u in [0, 1] between waypoints w and w + 1.
  void interpolate(SceneState& s, const PlanSegment& seg, const Resolved& res, std::size_t w,
                   double u) const {
    const auto& a = seg.waypoints[w];
    const auto& b = seg.waypoints[std::min(w + 1, seg.waypoints.size() - 1)];
    std::vector<double> q(a.size());
    for (std::size_t v = 0; v < a.size(); ++v) {
      const double delta = seg.base && v == 2 ? detail::wrap(b[v] - a[v]) : b[v] - a[v];
      q[v] = a[v] + u * delta;
    }
    setWaypoint(s, seg, res, q);
    // Furniture follows linearly in time over the segment.
    const double total = seg.times.back();
    const double t =
        seg.times[w] + u * (seg.times[std::min(w + 1, seg.times.size() - 1)] - seg.times[w]);
    const double progress = total > 0 ? std::clamp(t / total, 0.0, 1.0) : 1.0;
    for (const auto& m : res.furniture)
      s.setVariable(m.robot, m.variable, m.from + progress * (m.to - m.from));
  }

  std::string stateText(const PlanSegment& seg, std::size_t w, double u) const {
    if (u <= 0) return "waypoint " + std::to_string(w + 1);
    return "the state " + num(u) + " of the way from waypoint " + std::to_string(w + 1) + " to " +
           std::to_string(w + 2) + (seg.base ? " of the base path" : "");
  }

  // Every state of a segment at the resolution: the first waypoint in full,
  // then steps no larger than the resolution in any variable (the base's
  // x, y and yaw, the arm's joints, the furniture that moves along).
  void checkMotion(int k, int si, const PlanSegment& seg, const Resolved& res) {
    const collision::CollisionQuery q = queryFor(res, true);
    SceneState s = state_;
    const double total = seg.times.back();
    auto furnitureAt = [&](const Resolved::Furniture& m, std::size_t w) {
      const double p = total > 0 ? std::clamp(seg.times[w] / total, 0.0, 1.0) : 1.0;
      return m.from + p * (m.to - m.from);
    };
    if (seg.waypoints.size() == 1) {
      // A segment that holds one configuration; furniture moving along it
      // sweeps from its start to its end value there.
      interpolate(s, seg, res, 0, 0);
      double span = 0;
      for (const auto& m : res.furniture) span = std::max(span, std::abs(m.to - m.from));
      const auto steps = static_cast<std::size_t>(std::ceil(span / resolution_));
      for (std::size_t j = 0; j <= steps; ++j) {
        const double u = steps == 0 ? 1.0 : static_cast<double>(j) / static_cast<double>(steps);
        for (const auto& m : res.furniture)
          s.setVariable(m.robot, m.variable, m.from + u * (m.to - m.from));
        if (collides(k, si, 0, 0, s, q, "waypoint 1")) return;
      }
      return;
    }
    for (std::size_t w = 0; w + 1 < seg.waypoints.size(); ++w) {
      const auto& a = seg.waypoints[w];
      const auto& b = seg.waypoints[w + 1];
      double span = 0;
      for (std::size_t v = 0; v < a.size(); ++v)
        span =
            std::max(span, std::abs(seg.base && v == 2 ? detail::wrap(b[v] - a[v]) : b[v] - a[v]));
      for (const auto& m : res.furniture)
        span = std::max(span, std::abs(furnitureAt(m, w + 1) - furnitureAt(m, w)));
      const double stepsD = std::ceil(span / resolution_);
      if (!(stepsD <= static_cast<double>(kMaxStepsPerMove))) {
        fail(Check::Collision, k, si, static_cast<int>(w), "",
             "the move from waypoint " + std::to_string(w + 1) + " to " + std::to_string(w + 2) +
                 " spans " + num(span) + " (rad or m): more than " +
                 std::to_string(kMaxStepsPerMove) + " states at resolution " + num(resolution_) +
                 ", which the verifier does not check");
        return;
      }
      const auto steps = std::max<std::size_t>(1, static_cast<std::size_t>(stepsD));
      for (std::size_t j = w == 0 ? 0 : 1; j <= steps; ++j) {
        if ((j & 63) == 0 && budgetExhausted()) return;
        const double u = static_cast<double>(j) / static_cast<double>(steps);
        if (j == steps) {
          interpolate(s, seg, res, w + 1, 0);
          if (collides(k, si, static_cast<int>(w + 1), 0, s, q, stateText(seg, w + 1, 0))) return;
        } else {
          interpolate(s, seg, res, w, u);
          if (collides(k, si, static_cast<int>(w), u, s, q, stateText(seg, w, u))) return;
        }
      }
    }
  }

  // A black box: the planner knows where it starts and ends, not how it
  // moves. The start is checked in full; the furniture it moves sweeps from
  // its pre- to its post-skill value along a straight line in joint space,
  // checked at the resolution against every body but the acting robot (and
  // what it holds); the end (the post-skill model) is checked after the
  // effect (checkBlackBoxEnd).
  void checkBlackBoxStart(int k, int si, const PlanSegment& seg, const Resolved& res) {
    const collision::CollisionQuery q = queryFor(res, false);
    SceneState s = state_;
    setWaypoint(s, seg, res, seg.waypoints.front());
    if (collides(k, si, 0, 0, s, q, "the black box's start")) return;
    double span = 0;
    for (const auto& m : res.furniture) span = std::max(span, std::abs(m.to - m.from));
    if (span == 0) return;
    collision::CollisionQuery sweep = queryFor(res, true);
    sweep.contactObjects.clear();
    sweep.contactRobots.clear();
    sweep.ignoredRobots = {robot_};
    const auto steps = static_cast<std::size_t>(std::ceil(span / resolution_));
    for (std::size_t j = 0; j <= steps; ++j) {
      const double u = static_cast<double>(j) / static_cast<double>(steps);
      for (const auto& m : res.furniture)
        s.setVariable(m.robot, m.variable, m.from + u * (m.to - m.from));
      std::string what = "the furniture sweep at";
      for (const auto& m : res.furniture)
        what += " " + m.name + " = " + num(m.from + u * (m.to - m.from));
      if (collides(k, si, 0, u, s, sweep, what)) return;
    }
  }

  void checkBlackBoxEnd(int k, int si, const PlanSegment& seg, const Resolved& res) {
    const collision::CollisionQuery q = queryFor(res, false);
    collides(k, si, static_cast<int>(seg.waypoints.size() - 1), 0, state_, q,
             "the post-skill model (the world the black box leaves)");
  }

  // ------------------------------------------------------------ playback
  // A playback skill's tool follows its path: at waypoint i the tool is at
  // path pose i in the frame of initiation.end_effector.relative_to (the
  // frame as it is in that state), within that envelope's tolerances.
  void checkPlaybackPath(int k, int si, const PlanSegment& seg, const Resolved& res,
                         const SkillSpec& spec, const Arguments& args,
                         const scene::EndEffector* ee) {
    if (!spec.initiation.endEffector || !ee) {
      fail(Check::PlaybackPath, k, si, -1, "",
           spec.name + " has no end effector to follow its path with");
      return;
    }
    const auto& env = *spec.initiation.endEffector;
    if (seg.waypoints.size() != spec.path.size()) {
      fail(Check::PlaybackPath, k, si, -1, segmentPath(k, si, "waypoints"),
           "the skill segment has " + std::to_string(seg.waypoints.size()) + " waypoints, " +
               spec.name + "'s path has " + std::to_string(spec.path.size()) + " poses");
      return;
    }
    const std::string entity = args[env.relativeTo];
    SceneState s = state_;
    for (std::size_t w = 0; w < seg.waypoints.size(); ++w) {
      interpolate(s, seg, res, w, 0);
      const auto frame = detail::entityPose(s, entity);
      if (!frame) {
        fail(Check::PlaybackPath, k, si, -1, "", quoted(entity) + " is not in the scene");
        return;
      }
      const auto e = detail::poseError(*frame * spec.path[w], detail::toolPose(s, robot_, *ee));
      if (!detail::within(e, env.positionTolerance, env.orientationTolerance)) {
        fail(Check::PlaybackPath, k, si, static_cast<int>(w), "",
             "the tool " + quoted(ee->name) + " is " + num(e.position) + " m and " +
                 num(e.orientation) + " rad from pose " + std::to_string(w + 1) + " of " +
                 spec.name + "'s path relative to " + quoted(entity) + " (tolerances " +
                 num(env.positionTolerance) + " m, " + num(env.orientationTolerance) + " rad)");
        return;
      }
    }
  }

  // ------------------------------------------------------------- world
  void moveAlong(const PlanSegment& seg, const Resolved& res) {
    setWaypoint(state_, seg, res, seg.waypoints.back());
    for (const auto& m : res.furniture) state_.setVariable(m.robot, m.variable, m.to);
  }

  // The skill's effect on what is held, from the project (the plan does not
  // say it): attach where the hand is at a grasp of the object, detach.
  void applyEffect(int k, int si, const SkillSpec& spec, const Arguments& args,
                   const scene::EndEffector* ee) {
    if (!spec.termination.attach.empty()) {
      const std::string name = args[spec.termination.attach];
      const auto o = scene_.findObject(name);
      if (!o || !ee) {
        fail(Check::Attachment, k, si, -1, "",
             !o ? quoted(name) + " is not an object of the scene"
                : "the robot has no end effector to hold " + quoted(name) + " with");
        return;
      }
      checkGrasp(k, si, *o, *ee);
      state_.attach(*o, robot_, ee->link);
    }
    if (!spec.termination.detach.empty()) {
      const auto o = scene_.findObject(args[spec.termination.detach]);
      if (o && state_.attachment(*o) && state_.attachment(*o)->robot == robot_) state_.detach(*o);
    }
  }

  void checkGrasp(int k, int si, int object, const scene::EndEffector& ee) {
    const std::string& name = scene_.objects[static_cast<std::size_t>(object)].name;
    const auto* os = project_.findObject(name);
    if (!os || os->grasps.empty()) {
      fail(Check::Attachment, k, si, -1, "",
           quoted(name) + " is attached, but the project lists no grasps of it");
      return;
    }
    const Transform tool = detail::toolPose(state_, robot_, ee);
    const auto nearest = detail::nearestPose(os->grasps, state_.objectPose(object), tool);
    if (!detail::within(nearest->error, kGraspPosition, kGraspOrientation))
      fail(Check::Attachment, k, si, -1, "",
           quoted(name) + " is attached where the tool " + quoted(ee.name) + " is " +
               num(nearest->error.position) + " m and " + num(nearest->error.orientation) +
               " rad from its nearest grasp (" + std::to_string(nearest->index + 1) +
               "; tolerances " + num(kGraspPosition) + " m, " + num(kGraspOrientation) + " rad)");
  }

  // ---------------------------------------------------------- termination
  void checkTermination(int k, const SkillSpec& spec, const Arguments& args,
                        const scene::EndEffector* ee, const std::optional<SceneState>& endOfSkill) {
    const auto& term = spec.termination;
    if (term.base) {
      // A navigation skill before a skill about the same entity ends in
      // that skill's initiation base envelope instead (it is the head of
      // that skill's CIP, checked when the next action starts); its own
      // `within` region holds either way.
      bool deferred = false;
      if (kindOf(spec) == Kind::Navigation &&
          static_cast<std::size_t>(k + 1) < plan_.actions.size()) {
        const PlanAction& next = plan_.actions[static_cast<std::size_t>(k + 1)];
        if (const SkillSpec* ns = project_.findSkillForAction(lower(next.action));
            ns && ns->initiation.base) {
          const Arguments nextArgs(*ns, next.args);
          deferred = nextArgs[ns->initiation.base->relativeTo] == args[term.base->relativeTo];
        }
      }
      if (!deferred) {
        checkBase(k, -1, *term.base, args, "termination", Check::Termination);
      } else if (!term.base->within.empty()) {
        const auto* region = scene_.findRegion(args[term.base->within]);
        const Planar base = detail::planarOf(state_.basePose(robot_));
        if (!region || !detail::withinRegion(*region, base))
          fail(Check::Termination, k, -1, -1, "",
               "the base (" + num(base.x) + ", " + num(base.y) + ") is outside region " +
                   quoted(args[term.base->within]));
      }
    }
    if (stop_) return;
    if (term.endEffector) {
      if (!endOfSkill)
        fail(Check::Termination, k, -1, -1, "", spec.name + " has no skill segment to end in");
      else
        checkToolPose(k, -1, -1, *endOfSkill, *term.endEffector, args, ee, "termination",
                      Check::Termination);
    }
    for (const auto& c : term.furniture) {
      const std::string name = args[c.furniture];
      const auto r = scene_.findRobot(name);
      const auto v = r ? scene_.robots[static_cast<std::size_t>(*r)].model->findVariable(c.joint)
                       : std::nullopt;
      if (!r || !v) {
        fail(Check::Termination, k, -1, -1, "",
             "the termination envelope changes " + quoted(name + "." + c.joint) +
                 ", which is not a furniture joint of the scene");
        continue;
      }
      const double value = state_.configuration(*r)[static_cast<std::size_t>(*v)];
      if (std::abs(value - c.value) > kValueTolerance)
        fail(Check::Termination, k, -1, -1, "",
             name + "." + c.joint + " is " + num(value) + " after " + spec.name + ", not " +
                 num(c.value));
    }
    if (!term.attach.empty()) {
      const std::string name = args[term.attach];
      const auto o = scene_.findObject(name);
      if (!o || !heldBy(state_, *o, ee))
        fail(Check::Termination, k, -1, -1, "",
             quoted(name) + " is not in the hand after " + spec.name);
    }
    if (!term.detach.empty()) {
      const std::string name = args[term.detach];
      const auto o = scene_.findObject(name);
      if (o && state_.attachment(*o))
        fail(Check::Termination, k, -1, -1, "", quoted(name) + " is still held after " + spec.name);
    }
  }

  // Rule 4 and "Supported placements": a released object against every
  // other body (the hand included) in the world after the action, resting
  // on a support: the first body below its bounding box's bottom centre,
  // at most planner.placement_tolerance below, and the place_on entity when
  // the skill names one.
  void checkReleased(int k, const PlanAction& a, const SkillSpec& spec, const Arguments& args) {
    if (spec.termination.detach.empty()) return;
    const std::string name = args[spec.termination.detach];
    const auto o = scene_.findObject(name);
    if (!o || state_.attachment(*o)) return;  // reported by termination
    const int last = static_cast<int>(a.segments.size()) - 1;
    const int lastWaypoint =
        last >= 0 ? static_cast<int>(a.segments.back().waypoints.size()) - 1 : -1;
    collision::CollisionQuery q;
    q.allContacts = true;
    q.maxContacts = 8;
    q.extraActiveObjects = {*o};
    ++out_.statesChecked;
    if (const auto r = world_.check(state_, q); r.collision) {
      fail(Check::Collision, k, last, lastWaypoint, "",
           quoted(name) + " is left where it collides: " + r.describe(), 0, pairsOf(r));
      return;
    }
    scene::Vec3 mn, mx;
    world_.bodyBounds(state_, {collision::BodyId::Kind::Object, *o, -1}, mn, mx);
    if (mn.x > mx.x) return;  // no geometry: nothing to rest
    const scene::Vec3 from{(mn.x + mx.x) / 2, (mn.y + mx.y) / 2, mn.z};
    collision::CollisionQuery probe;
    probe.ignoredObjects = {*o};
    const auto hit = world_.probeDown(state_, from, kProbeDepth, probe);
    const double tolerance = placementTolerance();
    if (!hit) {
      fail(Check::Placement, k, -1, -1, "",
           quoted(name) + " is unsupported: nothing lies below it within " + num(kProbeDepth) +
               " m");
      return;
    }
    if (hit->gap > tolerance) {
      fail(Check::Placement, k, -1, -1, "",
           quoted(name) + " is unsupported: " + num(hit->gap) + " m above " + quoted(hit->name) +
               " (tolerance " + num(tolerance) + " m)");
      return;
    }
    if (!spec.termination.placeOn.empty()) {
      const std::string surface = args[spec.termination.placeOn];
      std::string support;
      if (hit->body.kind == collision::BodyId::Kind::Object)
        support = scene_.objects[static_cast<std::size_t>(hit->body.index)].name;
      else
        support = scene_.robots[static_cast<std::size_t>(hit->body.index)].name;
      if (support != surface)
        fail(Check::Placement, k, -1, -1, "",
             quoted(name) + " rests on " + quoted(hit->name) + ", not on " + quoted(surface) +
                 " (" + spec.name + " places it on " + quoted(surface) + ")");
    }
  }

  // planner.placement_tolerance (default 0.005 m).
  double placementTolerance() const {
    const double t = project_.planner.placementTolerance;
    return t > 0 && std::isfinite(t) ? t : kDefaultPlacementTolerance;
  }

  // The verifier checks on the exact geometry always: it must not share
  // the planner's proxies, so a proxy bug cannot hide itself.
  static collision::CollisionWorld::Options exactGeometry() {
    collision::CollisionWorld::Options o;
    o.geometry = collision::CollisionWorld::Geometry::Exact;
    return o;
  }

  const project::LoadedProject& lp_;
  const project::Project& project_;
  const scene::Scene& scene_;
  const PlanDocument& plan_;
  const VerifyOptions& options_;
  VerifyResult& out_;
  collision::CollisionWorld world_;
  SceneState state_;
  double resolution_ = 0.02;
  int robot_ = -1;
  bool stop_ = false;
  validate::ValidationResult symbolic_;
  std::vector<std::vector<std::string>> symbolicStates_;
};

}  // namespace

VerifyResult verifyPlan(const project::LoadedProject& project, const PlanDocument& plan,
                        const VerifyOptions& options) {
  VerifyResult out;
  try {
    if (!project.ok()) {
      out.inputError = true;
      out.failures.push_back(
          {Check::Schema, -1, -1, -1, 0, "", "", "the project did not load without errors", {}});
      return out;
    }
    Verifier v(project, plan, options, out);
    v.run();
    out.valid = out.failures.empty() && out.stopped == StopReason::None;
  } catch (const std::bad_alloc&) {
    out.valid = false;
    out.failures.push_back(
        {Check::Schema, -1, -1, -1, 0, "", "", "out of memory while verifying", {}});
  } catch (const std::exception& e) {
    out.valid = false;
    out.failures.push_back({Check::Schema,
                            -1,
                            -1,
                            -1,
                            0,
                            "",
                            "",
                            std::string("the verifier failed: ") + e.what(),
                            {}});
  }
  return out;
}

VerifyResult verifyPlanText(const project::LoadedProject& project, std::string_view json,
                            const VerifyOptions& options) {
  const PlanReadResult read = readPlanDocument(json);
  if (!read.document) {
    VerifyResult out;
    out.inputError = true;
    for (const auto& e : read.errors) {
      Failure f;
      f.check = Check::Schema;
      f.path = e.path;
      f.message = e.where() + ": " + e.message;
      out.failures.push_back(std::move(f));
      if (options.maxFailures > 0 && out.failures.size() >= options.maxFailures) break;
    }
    return out;
  }
  return verifyPlan(project, *read.document, options);
}

}  // namespace tasp::verify
