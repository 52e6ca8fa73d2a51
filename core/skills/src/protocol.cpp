// core/skills external skill protocol "tasp.skill/1" (docs/skill-protocol.md):
// requests written and replies read with nlohmann::json, every reply checked
// against the scene before it becomes a SceneState.
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <string_view>
#include <vector>

#include "tasp/scene/transform.hpp"
#include "tasp/skills/external.hpp"

namespace tasp::skills {

namespace {

using nlohmann::json;
using nlohmann::ordered_json;
using scene::SceneState;
using scene::Transform;

// ------------------------------------------------------------------ writing

ordered_json poseJson(const Transform& t) {
  const scene::Quat q = scene::toQuat(t.rotation);
  ordered_json p = ordered_json::object();
  p["xyz"] = ordered_json::array({t.translation.x, t.translation.y, t.translation.z});
  p["quat"] = ordered_json::array({q.w, q.x, q.y, q.z});
  return p;
}

ordered_json stateJson(const SceneState& state) {
  const scene::Scene& sc = state.scene();
  ordered_json robots = ordered_json::object();
  for (std::size_t i = 0; i < sc.robots.size(); ++i) {
    const auto& inst = sc.robots[i];
    const int ri = static_cast<int>(i);
    ordered_json r = ordered_json::object();
    r["base"] = poseJson(state.basePose(ri));
    ordered_json joints = ordered_json::object();
    if (inst.model) {
      const auto q = state.configuration(ri);
      const auto& vars = inst.model->variables();
      for (std::size_t v = 0; v < vars.size() && v < q.size(); ++v) joints[vars[v].name] = q[v];
    }
    r["joints"] = std::move(joints);
    robots[inst.name] = std::move(r);
  }
  ordered_json objects = ordered_json::object();
  for (std::size_t i = 0; i < sc.objects.size(); ++i) {
    const int oi = static_cast<int>(i);
    ordered_json o = ordered_json::object();
    o["pose"] = poseJson(state.objectPose(oi));
    const auto& att = state.attachment(oi);
    if (att && att->robot >= 0 && static_cast<std::size_t>(att->robot) < sc.robots.size()) {
      const auto& holder = sc.robots[static_cast<std::size_t>(att->robot)];
      ordered_json a = ordered_json::object();
      a["robot"] = holder.name;
      a["link"] = holder.model ? holder.model->links().at(static_cast<std::size_t>(att->link)).name
                               : std::string();
      o["attached_to"] = std::move(a);
    } else {
      o["attached_to"] = nullptr;
    }
    objects[sc.objects[i].name] = std::move(o);
  }
  ordered_json s = ordered_json::object();
  s["robots"] = std::move(robots);
  s["objects"] = std::move(objects);
  return s;
}

std::string dump(const ordered_json& j) {
  // Invalid UTF-8 in a name must not throw: it is replaced (U+FFFD).
  return j.dump(-1, ' ', false, json::error_handler_t::replace);
}

// ------------------------------------------------------------------ reading

std::string fmtNumber(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.10g", v);
  return b;
}

std::string squote(std::string_view s) { return "'" + std::string(s) + "'"; }

template <class Names>
std::string nameList(const Names& names) {
  std::string s;
  std::size_t n = 0;
  for (const auto& name : names) {
    if (n == 12) {
      s += ", ...";
      break;
    }
    if (n++) s += ", ";
    s += name;
  }
  return n ? s : "none";
}

// Collects the first error with the place it happened.
class Reader {
 public:
  explicit Reader(std::string& error) : error_(error) {}

  bool fail(const std::string& where, const std::string& what) {
    error_ = where.empty() ? what : where + ": " + what;
    return false;
  }

  bool expectObject(const json& j, const std::string& where) {
    if (j.is_object()) return true;
    return fail(where, std::string("expected an object, got ") + j.type_name());
  }

  // Every key of `j` must be one of `allowed`.
  bool onlyKeys(const json& j, const std::string& where,
                std::initializer_list<const char*> allowed) {
    for (auto it = j.begin(); it != j.end(); ++it) {
      const std::string& key = it.key();
      if (std::none_of(allowed.begin(), allowed.end(), [&](const char* a) { return key == a; })) {
        std::vector<std::string> names(allowed.begin(), allowed.end());
        return fail(where.empty() ? "reply" : where,
                    "unknown key " + squote(key) + " (expected " + nameList(names) + ")");
      }
    }
    return true;
  }

  bool number(const json& j, const std::string& where, double& out) {
    if (!j.is_number()) return fail(where, std::string("expected a number, got ") + j.type_name());
    out = j.get<double>();
    if (!std::isfinite(out)) return fail(where, "non-finite number");
    return true;
  }

  bool numbers(const json& j, const std::string& where, std::size_t n, double* out) {
    if (!j.is_array() || j.size() != n)
      return fail(where, "expected an array of " + std::to_string(n) + " numbers, got " +
                             (j.is_array() ? "an array of " + std::to_string(j.size())
                                           : std::string(j.type_name())));
    for (std::size_t i = 0; i < n; ++i)
      if (!number(j[i], where + "[" + std::to_string(i) + "]", out[i])) return false;
    return true;
  }

  bool pose(const json& j, const std::string& where, Transform& out) {
    if (!expectObject(j, where) || !onlyKeys(j, where, {"xyz", "quat"})) return false;
    if (!j.contains("xyz")) return fail(where, "missing \"xyz\"");
    if (!j.contains("quat")) return fail(where, "missing \"quat\" ([w, x, y, z])");
    double t[3], q[4];
    if (!numbers(j["xyz"], where + ".xyz", 3, t)) return false;
    if (!numbers(j["quat"], where + ".quat", 4, q)) return false;
    const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    if (std::abs(n - 1) > 1e-3)
      return fail(where + ".quat", "not a unit quaternion (norm " + fmtNumber(n) +
                                       "; expected [w, x, y, z] with norm 1)");
    out.rotation = scene::fromQuat({q[0], q[1], q[2], q[3]});
    out.translation = {t[0], t[1], t[2]};
    return true;
  }

  bool robots(const json& j, SceneState& state) {
    const std::string where = "state.robots";
    if (!expectObject(j, where)) return false;
    const scene::Scene& sc = state.scene();
    for (const auto& [name, entry] : j.items()) {
      const std::string at = where + "." + name;
      const auto ri = sc.findRobot(name);
      if (!ri) {
        std::vector<std::string> names;
        for (const auto& r : sc.robots) names.push_back(r.name);
        return fail(at,
                    "unknown robot " + squote(name) + " (the scene has " + nameList(names) + ")");
      }
      const auto& inst = sc.robots[static_cast<std::size_t>(*ri)];
      if (!expectObject(entry, at) || !onlyKeys(entry, at, {"base", "joints"})) return false;
      if (entry.contains("base")) {
        Transform base;
        if (!pose(entry["base"], at + ".base", base)) return false;
        state.setBasePose(*ri, base);
      }
      if (!entry.contains("joints")) continue;
      const json& joints = entry["joints"];
      if (!expectObject(joints, at + ".joints")) return false;
      const auto cur = state.configuration(*ri);
      std::vector<double> q(cur.begin(), cur.end());
      for (const auto& [jname, value] : joints.items()) {
        const std::string jat = at + ".joints." + jname;
        const auto vi = inst.model ? inst.model->findVariable(jname) : std::nullopt;
        if (!vi) {
          if (inst.model) {
            if (const auto ji = inst.model->findJoint(jname)) {
              const auto& joint = inst.model->joints()[static_cast<std::size_t>(*ji)];
              return fail(jat, "joint " + squote(jname) + " of robot " + squote(name) + " is " +
                                   (joint.mimicLeader >= 0 ? "a mimic joint" : "a fixed joint") +
                                   ", not a variable (it cannot be set)");
            }
          }
          std::vector<std::string> names;
          if (inst.model)
            for (const auto& v : inst.model->variables()) names.push_back(v.name);
          return fail(jat, "unknown joint " + squote(jname) + " of robot " + squote(name) +
                               " (its joints: " + nameList(names) + ")");
        }
        double v = 0;
        if (!number(value, jat, v)) return false;
        const auto& var = inst.model->variables()[static_cast<std::size_t>(*vi)];
        if (!var.continuous && (v < var.lower - 1e-9 || v > var.upper + 1e-9))
          return fail(jat, fmtNumber(v) + " is outside the joint's limits [" +
                               fmtNumber(var.lower) + ", " + fmtNumber(var.upper) + "]");
        q[static_cast<std::size_t>(*vi)] = v;
      }
      state.setConfiguration(*ri, q);
    }
    return true;
  }

  bool objects(const json& j, SceneState& state) {
    const std::string where = "state.objects";
    if (!expectObject(j, where)) return false;
    const scene::Scene& sc = state.scene();
    for (const auto& [name, entry] : j.items()) {
      const std::string at = where + "." + name;
      const auto oi = sc.findObject(name);
      if (!oi) {
        std::vector<std::string> names;
        for (const auto& o : sc.objects) names.push_back(o.name);
        return fail(at,
                    "unknown object " + squote(name) + " (the scene has " + nameList(names) + ")");
      }
      if (!expectObject(entry, at) || !onlyKeys(entry, at, {"pose", "attached_to"})) return false;

      // Check everything before changing anything.
      std::optional<Transform> newPose;
      if (entry.contains("pose")) {
        Transform p;
        if (!pose(entry["pose"], at + ".pose", p)) return false;
        newPose = p;
      }
      bool setAttachment = false;
      int holder = -1, link = -1;
      if (entry.contains("attached_to")) {
        setAttachment = true;
        const json& a = entry["attached_to"];
        const std::string aat = at + ".attached_to";
        if (!a.is_null()) {
          if (!a.is_object())
            return fail(aat, std::string("expected an object or null, got ") + a.type_name());
          if (!onlyKeys(a, aat, {"robot", "link"})) return false;
          if (!a.contains("robot") || !a["robot"].is_string())
            return fail(aat + ".robot", "expected the holding robot's name (a string)");
          if (!a.contains("link") || !a["link"].is_string())
            return fail(aat + ".link", "expected a link name (a string)");
          const std::string rname = a["robot"].get<std::string>();
          const std::string lname = a["link"].get<std::string>();
          const auto ri = sc.findRobot(rname);
          if (!ri) return fail(aat + ".robot", "unknown robot " + squote(rname));
          const auto& inst = sc.robots[static_cast<std::size_t>(*ri)];
          const auto li = inst.model ? inst.model->findLink(lname) : std::nullopt;
          if (!li) {
            std::vector<std::string> names;
            if (inst.model)
              for (const auto& l : inst.model->links()) names.push_back(l.name);
            return fail(aat + ".link", "robot " + squote(rname) + " has no link " + squote(lname) +
                                           " (its links: " + nameList(names) + ")");
          }
          holder = *ri;
          link = *li;
        }
      }

      const std::optional<scene::Attachment> before = state.attachment(*oi);
      if (newPose) state.setObjectPose(*oi, *newPose);  // detaches
      if (setAttachment) {
        if (holder >= 0)
          state.attach(*oi, holder, link);
        else if (state.attachment(*oi))
          state.detach(*oi);
      } else if (newPose && before) {
        state.attach(*oi, before->robot, before->link);  // still held, at the new pose
      }
    }
    return true;
  }

  bool stateEntry(const json& j, SceneState& state) {
    if (!expectObject(j, "state") || !onlyKeys(j, "state", {"robots", "objects"})) return false;
    // Robots first: objects attached in the reply attach at the robots' end pose.
    if (j.contains("robots") && !robots(j["robots"], state)) return false;
    if (j.contains("objects") && !objects(j["objects"], state)) return false;
    return true;
  }

 private:
  std::string& error_;
};

// Builds the DOM from SAX events, like json::parse, but says *where* a
// number overflows a double (json::parse only names the literal), rejects
// duplicate keys (json::parse keeps the last silently) and bounds nesting.
class ReplyBuilder {
 public:
  json root;
  std::string problem;      // set when we stopped the parse ourselves
  std::string syntaxError;  // the parser's message on a syntax error
  std::size_t errorPosition = 0;

  bool null() { return add(nullptr); }
  bool boolean(bool v) { return add(v); }
  bool number_integer(json::number_integer_t v) { return add(v); }
  bool number_unsigned(json::number_unsigned_t v) { return add(v); }
  bool number_float(json::number_float_t v, const json::string_t& literal) {
    if (!std::isfinite(v)) {
      problem = path(frames_.size()) + ": non-finite number " + literal +
                " (out of the range of a double)";
      return false;
    }
    return add(v);
  }
  bool string(json::string_t& v) { return add(std::move(v)); }
  bool binary(json::binary_t& v) { return add(json::binary(v)); }
  bool start_object(std::size_t /*elements*/) { return open(json::object()); }
  bool key(json::string_t& k) {
    if (frames_.back().value->contains(k)) {
      const std::string parent = path(frames_.size() - 1);
      problem = (parent == "reply" ? k : parent + "." + k) + ": duplicate key " + squote(k);
      return false;
    }
    frames_.back().key = std::move(k);
    return true;
  }
  bool end_object() { return close(); }
  bool start_array(std::size_t /*elements*/) { return open(json::array()); }
  bool end_array() { return close(); }
  bool parse_error(std::size_t position, const std::string& lastToken, const json::exception& e) {
    if (e.id == 406) {  // the lexer's "number overflow": say where
      problem = path(frames_.size()) + ": non-finite number " + lastToken +
                " (out of the range of a double)";
      return false;
    }
    errorPosition = position;
    syntaxError = e.what();
    return false;
  }

 private:
  struct Frame {
    json* value;
    std::string key;  // objects: the member being read
  };
  static constexpr std::size_t kMaxDepth = 64;

  // Where the value being read at nesting `depth` goes, e.g.
  // state.robots.arm.joints.j1 or state.objects.b1.pose.xyz[1].
  [[nodiscard]] std::string path(std::size_t depth) const {
    std::string p;
    for (std::size_t i = 0; i < depth; ++i) {
      const json& v = *frames_[i].value;
      if (v.is_object()) {
        if (!p.empty()) p += ".";
        p += frames_[i].key;
      } else {
        // An array's open child has been added already; the next value not.
        const std::size_t index = i + 1 < frames_.size() ? v.size() - 1 : v.size();
        p += "[" + std::to_string(index) + "]";
      }
    }
    return p.empty() ? "reply" : p;
  }

  json* place(json&& v) {
    if (frames_.empty()) {
      root = std::move(v);
      return &root;
    }
    json& parent = *frames_.back().value;
    if (parent.is_object()) {
      json& slot = parent[frames_.back().key];
      slot = std::move(v);
      return &slot;
    }
    parent.push_back(std::move(v));
    return &parent.back();
  }
  bool add(json v) {
    place(std::move(v));
    return true;
  }
  bool open(json container) {
    if (frames_.size() >= kMaxDepth) {
      problem =
          path(frames_.size()) + ": nested deeper than " + std::to_string(kMaxDepth) + " levels";
      return false;
    }
    frames_.push_back({place(std::move(container)), {}});
    return true;
  }
  bool close() {
    frames_.pop_back();
    return true;
  }

  // Pointers stay valid: a container only grows while it is the innermost
  // open one, and only then are its children's addresses not held.
  std::vector<Frame> frames_;
};

std::string parseErrorText(const std::string& text, std::string what, std::size_t byte) {
  // "[json.exception.parse_error.101] parse error at line 1, column 2: ..."
  if (const auto p = what.find("] "); p != std::string::npos && what.rfind("[json", 0) == 0)
    what = what.substr(p + 2);
  std::string s = "reply is not JSON: " + what + " (byte " + std::to_string(byte) + ")";
  const std::size_t at = byte > 0 ? byte - 1 : 0;
  if (at < text.size() && (text.compare(at, 3, "NaN") == 0 || text.compare(at, 3, "nan") == 0 ||
                           text.compare(at, 8, "Infinity") == 0 || text.compare(at, 3, "inf") == 0))
    s += "; non-finite numbers (NaN, Infinity) are not allowed";
  return s;
}

std::string lastLine(const std::string& s, std::size_t maxChars = 200) {
  std::size_t end = s.find_last_not_of(" \t\r\n");
  if (end == std::string::npos) return "";
  const std::size_t begin = s.rfind('\n', end);
  std::string line = s.substr(begin == std::string::npos ? 0 : begin + 1,
                              end + 1 - (begin == std::string::npos ? 0 : begin + 1));
  if (line.size() > maxChars) line = line.substr(0, maxChars) + "...";
  return line;
}

}  // namespace

std::string encodeSceneState(const SceneState& state) { return dump(stateJson(state)); }

std::string encodeSkillRequest(const SkillRequest& request) {
  ordered_json j = ordered_json::object();
  j["protocol"] = kSkillProtocol;
  j["skill"] = request.skill;
  j["action"] = request.action;
  ordered_json args = ordered_json::object();
  for (const auto& [param, value] : request.arguments) args[param] = value;
  j["arguments"] = std::move(args);
  j["seed"] = request.seed;
  j["scene_file"] = request.state ? request.state->scene().sourcePath : std::string();
  j["state"] = request.state ? stateJson(*request.state) : ordered_json(nullptr);
  j["nominal"] = request.nominal ? stateJson(*request.nominal) : ordered_json(nullptr);
  return dump(j);
}

std::optional<SkillReply> parseSkillReply(const std::string& text, const SceneState& start,
                                          std::string& error) {
  error.clear();
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) {
    error = "empty reply (the skill wrote nothing on stdout)";
    return std::nullopt;
  }
  ReplyBuilder builder;
  bool parsed = false;
  try {
    parsed = json::sax_parse(text, &builder);
  } catch (const json::exception& e) {
    error = std::string("reply is not JSON: ") + e.what();
    return std::nullopt;
  }
  if (!parsed) {
    error = !builder.problem.empty()
                ? builder.problem
                : parseErrorText(text, builder.syntaxError, builder.errorPosition);
    return std::nullopt;
  }
  const json& j = builder.root;

  Reader rd(error);
  if (!j.is_object()) {
    rd.fail("reply", std::string("expected a JSON object, got ") + j.type_name());
    return std::nullopt;
  }
  if (!j.contains("protocol") || !j["protocol"].is_string()) {
    rd.fail("reply", std::string("missing \"protocol\": \"") + kSkillProtocol + "\"");
    return std::nullopt;
  }
  const std::string protocol = j["protocol"].get<std::string>();
  if (protocol != kSkillProtocol) {
    if (protocol.rfind("tasp.skill/", 0) == 0)
      rd.fail("protocol", "unsupported protocol version " + squote(protocol) + " (expected " +
                              kSkillProtocol + ")");
    else
      rd.fail("protocol",
              "wrong protocol " + squote(protocol) + " (expected " + kSkillProtocol + ")");
    return std::nullopt;
  }
  if (!rd.onlyKeys(j, "", {"protocol", "outcome", "message", "state"})) return std::nullopt;

  SkillReply reply;
  if (!j.contains("outcome") || !j["outcome"].is_string()) {
    rd.fail("outcome", "missing or not a string (expected \"success\" or \"failure\")");
    return std::nullopt;
  }
  const std::string outcome = j["outcome"].get<std::string>();
  if (outcome == "success") {
    reply.success = true;
  } else if (outcome != "failure") {
    rd.fail("outcome", "unknown outcome " + squote(outcome) + " (expected success or failure)");
    return std::nullopt;
  }
  if (j.contains("message")) {
    if (!j["message"].is_string()) {
      rd.fail("message", std::string("expected a string, got ") + j["message"].type_name());
      return std::nullopt;
    }
    reply.message = j["message"].get<std::string>();
  }
  const bool hasState = j.contains("state") && !j["state"].is_null();
  if (hasState || reply.success) {
    SceneState end = start;
    if (hasState && !rd.stateEntry(j["state"], end)) return std::nullopt;
    reply.endState = std::move(end);
  }
  return reply;
}

const char* toString(ExternalOutcome::Status status) {
  switch (status) {
    case ExternalOutcome::Status::Success: return "success";
    case ExternalOutcome::Status::SkillFailed: return "skill-failed";
    case ExternalOutcome::Status::Crashed: return "crashed";
    case ExternalOutcome::Status::TimedOut: return "timed-out";
    case ExternalOutcome::Status::Cancelled: return "cancelled";
    case ExternalOutcome::Status::BadReply: return "bad-reply";
    case ExternalOutcome::Status::SpawnFailed: return "spawn-failed";
  }
  return "?";
}

ExternalOutcome runExternalSkill(const ExternalSkill& skill, const SkillRequest& request,
                                 tasp::StopToken stop) {
  using S = ExternalOutcome::Status;
  ExternalOutcome out;
  const std::string who = "skill " + (request.skill.empty() ? skill.program : request.skill);
  if (!request.state) {
    out.status = S::SpawnFailed;
    out.message = who + ": the request has no world state";
    return out;
  }

  std::string input;
  try {
    input = encodeSkillRequest(request) + "\n";
  } catch (const std::exception& e) {
    out.status = S::SpawnFailed;
    out.message = who + ": cannot encode the request: " + e.what();
    return out;
  }

  const ProcessResult p = runProcess(skill.program, skill.args, input, skill.timeout,
                                     skill.workingDir, stop, skill.maxReplyBytes);
  out.seconds = p.seconds;
  out.exitCode = p.exitCode;
  out.signal = p.signal;
  constexpr std::size_t kTail = 2048;
  out.stderrTail = p.err.size() > kTail ? p.err.substr(p.err.size() - kTail) : p.err;
  if (p.errTruncated) out.stderrTail += "\n[stderr truncated]";
  const std::string errLine = lastLine(p.err);
  const std::string errNote = errLine.empty() ? "" : " (stderr: " + errLine + ")";

  switch (p.status) {
    case ProcessResult::Status::SpawnFailed:
      out.status = S::SpawnFailed;
      out.message = who + ": " + p.message;
      return out;
    case ProcessResult::Status::TimedOut:
      out.status = S::TimedOut;
      out.message = who + " timed out: " + p.message;
      return out;
    case ProcessResult::Status::Cancelled:
      out.status = S::Cancelled;
      out.message = who + " cancelled: " + p.message;
      return out;
    case ProcessResult::Status::Signaled:
      out.status = S::Crashed;
      out.message = who + " crashed: " + p.message + errNote;
      return out;
    case ProcessResult::Status::Exited: break;
  }
  if (p.exitCode != 0) {
    out.status = S::Crashed;
    out.message = who + " crashed: " + p.message + errNote;
    return out;
  }
  if (p.outTruncated) {
    out.status = S::BadReply;
    out.message = who + ": bad reply: longer than " + std::to_string(skill.maxReplyBytes) +
                  " bytes (the rest was discarded)";
    return out;
  }
  std::string error;
  auto reply = parseSkillReply(p.out, *request.state, error);
  if (!reply) {
    out.status = S::BadReply;
    out.message = who + ": bad reply: " + error;
    return out;
  }
  out.endState = std::move(reply->endState);
  if (reply->success) {
    out.status = S::Success;
    out.message = reply->message;
  } else {
    out.status = S::SkillFailed;
    out.message = reply->message.empty() ? who + " reported failure (no message)" : reply->message;
  }
  return out;
}

}  // namespace tasp::skills
