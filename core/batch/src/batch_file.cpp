// See batch_file.hpp; the format is docs/batch-format.md. The file is read
// with the project loader's strict YAML reader (core/scene's detail
// reader): unknown keys, wrong types and duplicates are located errors.
#include "tasp/batch/batch_file.hpp"

#include <glob.h>

#include <algorithm>
#include <charconv>
#include <filesystem>
#include <set>

#include "tasp/project/planner_options.hpp"
#include "tasp/scene/detail/yaml_reader.hpp"

namespace tasp::batch {
namespace {

namespace fs = std::filesystem;
using scene::detail::Fields;
using scene::detail::Keys;
using scene::detail::Reader;
using scene::detail::Value;

constexpr std::string_view kTopKeys[] = {"projects",     "seeds",  "settings",   "time_limit",
                                         "memory_limit", "output", "keep_plans", "wrapper"};
constexpr std::string_view kPddlKeys[] = {"domain", "problem"};
// A folder matched by a glob is a project when it holds this file.
constexpr const char* kProjectFileName = "project.yaml";

fs::path absoluteNormal(const fs::path& p) {
  std::error_code ec;
  fs::path a = fs::absolute(p, ec);
  return (ec ? p : a).lexically_normal();
}

std::string labelOf(const fs::path& file) {
  std::string s = file.filename() == kProjectFileName ? file.parent_path().filename().string()
                                                      : file.stem().string();
  for (char& c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.')) c = '_';
  return s.empty() ? "task" : s;
}

bool hasGlobCharacters(const std::string& s) { return s.find_first_of("*?[") != std::string::npos; }

std::vector<std::string> globMatches(const std::string& pattern) {
  std::vector<std::string> out;
  glob_t g{};
  if (::glob(pattern.c_str(), 0, nullptr, &g) == 0)
    for (std::size_t i = 0; i < g.gl_pathc; ++i) out.emplace_back(g.gl_pathv[i]);
  ::globfree(&g);
  std::sort(out.begin(), out.end());
  return out;
}

// "12" -> 12; nullopt when not all digits or out of range.
std::optional<std::uint64_t> wholeNumber(std::string_view s) {
  if (s.empty() || s.size() > 20) return std::nullopt;
  std::uint64_t v = 0;
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || p != s.data() + s.size()) return std::nullopt;
  return v;
}

class BatchLoader {
 public:
  BatchLoader(const Reader& r, const ChoiceNames& choices) : r_(r), choices_(choices) {}

  std::optional<BatchFile> load(const YAML::Node& root) {
    if (root.IsNull()) {
      r_.error(YAML::Mark(), "the batch file is empty; expected a mapping with " +
                                 scene::detail::joined(Keys(kTopKeys)));
      return std::nullopt;
    }
    auto top = r_.topMapping(root, "the batch file", "batch file", Keys(kTopKeys));
    if (!top) return std::nullopt;
    BatchFile f;
    f.path = r_.file();
    folder_ = absoluteNormal(fs::path(f.path)).parent_path();

    if (const Value* v = required(*top, "projects")) readTasks(*v, f);
    if (const Value* v = required(*top, "seeds")) readSeeds(*v, f);
    if (const Value* v = required(*top, "output")) {
      if (auto s = r_.name(*v)) f.output = absoluteNormal(folder_ / *s).string();
    }
    if (const Value* v = top->get("settings")) readMatrix(*v, f);
    if (const Value* v = top->get("time_limit")) {
      if (auto s = r_.seconds(*v)) f.timeLimit = *s;
    }
    if (const Value* v = top->get("memory_limit")) {
      if (auto m = r_.positive(*v)) f.memoryLimitMb = *m;
    }
    if (const Value* v = top->get("keep_plans")) {
      if (auto b = r_.boolean(*v)) f.keepPlans = *b;
    }
    if (const Value* v = top->get("wrapper")) readWrapper(*v, f);

    if (r_.diagnostics().hasErrors()) return std::nullopt;
    std::size_t runs = f.tasks.size() * f.seeds.size();
    for (const auto& [key, values] : f.matrix) {
      runs *= values.size();
      if (runs > kMaxRuns) break;
    }
    if (runs > kMaxRuns) {
      r_.error(top->mark, "the batch has more than " + std::to_string(kMaxRuns) +
                              " runs (projects x seeds x settings); split it");
      return std::nullopt;
    }
    return f;
  }

 private:
  const Value* required(const Fields& top, std::string_view key) {
    const Value* v = top.get(key);
    if (!v) r_.error(top.mark, "the batch file has no `" + std::string(key) + "`");
    return v;
  }

  void addProject(const fs::path& file, const YAML::Mark& at, BatchFile& f) {
    Task t;
    t.kind = Task::Kind::Project;
    t.project = absoluteNormal(file).string();
    t.label = labelOf(file);
    t.where = scene::detail::rangeOf(at);
    f.tasks.push_back(std::move(t));
  }

  void readTasks(const Value& v, BatchFile& f) {
    auto items = r_.list(v, "projects");
    if (!items) return;
    if (items->empty()) r_.error(v.mark, "`projects` is empty; name at least one project");
    for (const Value& item : *items) {
      if (item.node.IsMap()) {
        readPddlTask(item, f);
        continue;
      }
      auto text = r_.name(item);
      if (!text) continue;
      const fs::path p = folder_ / *text;
      if (hasGlobCharacters(*text)) {
        std::size_t found = 0;
        for (const std::string& m : globMatches(p.string())) {
          std::error_code ec;
          if (fs::is_directory(m, ec)) {
            // A folder matched by a glob counts when it holds a project.
            if (!fs::is_regular_file(fs::path(m) / kProjectFileName, ec)) continue;
            addProject(fs::path(m) / kProjectFileName, item.mark, f);
          } else {
            addProject(m, item.mark, f);
          }
          ++found;
        }
        if (found == 0)
          r_.error(item.mark, "the pattern " + tasp::quoted(*text) +
                                  " matches no project file or folder holding " + kProjectFileName +
                                  " (relative to the batch file's folder)");
        continue;
      }
      std::error_code ec;
      if (fs::is_directory(p, ec)) {
        if (!fs::is_regular_file(p / kProjectFileName, ec)) {
          r_.error(item.mark,
                   "the folder " + tasp::quoted(*text) + " holds no " + kProjectFileName);
          continue;
        }
        addProject(p / kProjectFileName, item.mark, f);
      } else if (fs::exists(p, ec)) {
        addProject(p, item.mark, f);
      } else {
        r_.error(item.mark, "the project " + tasp::quoted(*text) +
                                " does not exist (paths are relative to the batch file's folder)");
      }
    }
  }

  void readPddlTask(const Value& item, BatchFile& f) {
    auto m = r_.mapping(item, "PDDL task", Keys(kPddlKeys));
    if (!m) return;
    Task t;
    t.kind = Task::Kind::Pddl;
    t.where = scene::detail::rangeOf(item.mark);
    bool ok = true;
    for (std::string_view key : kPddlKeys) {
      const Value* v = m->get(key);
      if (!v) {
        r_.error(item.mark,
                 "a PDDL task needs `domain` and `problem`; `" + std::string(key) + "` is missing");
        ok = false;
        continue;
      }
      auto s = r_.name(*v);
      if (!s) {
        ok = false;
        continue;
      }
      const fs::path p = folder_ / *s;
      std::error_code ec;
      if (!fs::is_regular_file(p, ec)) {
        r_.error(v->mark, "the " + std::string(key) + " file " + tasp::quoted(*s) +
                              " does not exist (paths are relative to the batch file's folder)");
        ok = false;
      }
      (key == "domain" ? t.domain : t.problem) = absoluteNormal(p).string();
    }
    if (!ok) return;
    t.label = labelOf(t.problem);
    f.tasks.push_back(std::move(t));
  }

  // An integer, "A..B", or a list of those.
  void readSeeds(const Value& v, BatchFile& f) {
    std::vector<Value> items;
    if (v.node.IsSequence()) {
      auto l = r_.list(v, "seeds");
      if (!l) return;
      items = std::move(*l);
    } else {
      items.push_back(v);
    }
    if (items.empty()) r_.error(v.mark, "`seeds` is empty; give at least one seed");
    std::set<std::uint64_t> seen;
    for (const Value& item : items) {
      if (!item.node.IsScalar()) {
        r_.error(item.mark, "a seed must be a whole number or a range `A..B`, got " +
                                scene::detail::describe(item.node));
        continue;
      }
      const std::string s = item.node.Scalar();
      std::uint64_t from = 0, to = 0;
      if (const auto dots = s.find(".."); dots != std::string::npos) {
        const auto a = wholeNumber(std::string_view(s).substr(0, dots));
        const auto b = wholeNumber(std::string_view(s).substr(dots + 2));
        if (!a || !b || *a > *b) {
          r_.error(item.mark, "a seed range must be `A..B` with whole numbers A <= B, got " +
                                  tasp::quotedToken(s));
          continue;
        }
        from = *a;
        to = *b;
      } else {
        const auto n = r_.unsignedInteger(item);
        if (!n) continue;
        from = to = *n;
      }
      if (to - from >= kMaxRuns) {
        r_.error(item.mark, "the seed range " + tasp::quotedToken(s) + " holds more than " +
                                std::to_string(kMaxRuns) + " seeds");
        continue;
      }
      for (std::uint64_t x = from;; ++x) {
        if (seen.insert(x).second) f.seeds.push_back(x);
        if (x == to) break;
      }
    }
  }

  void readMatrix(const Value& v, BatchFile& f) {
    auto m = r_.mapping(v, "settings", std::nullopt);
    if (!m) return;
    for (const Fields::Entry& e : m->entries) {
      const project::PlannerOption* option = nullptr;
      for (const auto& o : project::plannerOptions())
        if (o.key == e.key) option = &o;
      if (!option) {
        std::vector<std::string_view> keys;
        for (const auto& o : project::plannerOptions())
          if (o.key != "seed" && o.key != "time_limit") keys.emplace_back(o.key);
        r_.error(e.keyMark, "unknown planner setting " + tasp::quoted(e.key) +
                                "; expected one of " + scene::detail::joined(Keys(keys)));
        continue;
      }
      if (e.key == "seed" || e.key == "time_limit") {
        r_.error(e.keyMark, "`" + e.key +
                                "` is not a setting of the matrix: use the batch file's `" +
                                (e.key == "seed" ? "seeds" : "time_limit") + "`");
        continue;
      }
      std::vector<Value> items;
      if (e.value.node.IsSequence()) {
        auto l = r_.list(e.value, e.key);
        if (!l) continue;
        items = std::move(*l);
      } else {
        items.push_back(e.value);
      }
      if (items.empty()) {
        r_.error(e.value.mark, "`" + e.key + "` has no values");
        continue;
      }
      std::vector<std::string> values;
      for (const Value& item : items) {
        if (!item.node.IsScalar()) {
          r_.error(item.mark, "a value of `" + e.key + "` must be a scalar, got " +
                                  scene::detail::describe(item.node));
          continue;
        }
        const std::string text = item.node.Scalar();
        project::PlannerSettings probe;
        if (auto why = project::setOptionValue(probe, e.key, text)) {
          r_.error(item.mark, *why);
          continue;
        }
        if (option->kind == project::PlannerOption::Kind::Choice && choices_) {
          const auto names = choices_(option->choicesOf);
          if (std::find(names.begin(), names.end(), text) == names.end()) {
            std::vector<std::string_view> keys(names.begin(), names.end());
            r_.error(item.mark, "`" + e.key + "` must be one of " +
                                    scene::detail::joined(Keys(keys)) + ", got " +
                                    tasp::quoted(text));
            continue;
          }
        }
        if (std::find(values.begin(), values.end(), text) != values.end()) {
          r_.error(item.mark, "`" + e.key + "` lists " + tasp::quoted(text) + " twice");
          continue;
        }
        values.push_back(text);
      }
      f.matrix.emplace_back(e.key, std::move(values));
    }
  }

  void readWrapper(const Value& v, BatchFile& f) {
    auto items = r_.list(v, "wrapper");
    if (!items) return;
    if (items->empty()) {
      r_.error(v.mark, "`wrapper` is empty; give the program and its arguments, or leave it out");
      return;
    }
    for (std::size_t i = 0; i < items->size(); ++i) {
      auto s = i == 0 ? r_.name((*items)[i]) : r_.string((*items)[i]);
      if (!s) return;
      if (i == 0) {
        // The program, relative to the batch file's folder when it has a slash.
        if (s->find('/') != std::string::npos) *s = absoluteNormal(folder_ / *s).string();
      }
      f.wrapper.push_back(*s);
    }
  }

  const Reader& r_;
  const ChoiceNames& choices_;
  fs::path folder_;
};

}  // namespace

std::vector<std::vector<Setting>> settingSets(const BatchFile& file) {
  std::vector<std::vector<Setting>> sets{{}};
  for (const auto& [key, values] : file.matrix) {
    std::vector<std::vector<Setting>> next;
    for (const auto& s : sets)
      for (const std::string& v : values) {
        auto t = s;
        t.emplace_back(key, v);
        next.push_back(std::move(t));
      }
    sets = std::move(next);
  }
  return sets;
}

std::vector<Run> expandRuns(const BatchFile& file) {
  const auto sets = settingSets(file);
  std::vector<Run> runs;
  for (std::size_t t = 0; t < file.tasks.size(); ++t)
    for (std::uint64_t seed : file.seeds)
      for (std::size_t k = 0; k < sets.size(); ++k) {
        char index[24];
        std::snprintf(index, sizeof index, "%03zu", t + 1);
        Run r;
        r.id = std::string(index) + "-" + file.tasks[t].label + "-s" + std::to_string(seed) + "-m" +
               std::to_string(k + 1);
        r.task = t;
        r.seed = seed;
        r.settingSet = k;
        r.settings = sets[k];
        runs.push_back(std::move(r));
      }
  return runs;
}

LoadedBatch loadBatchFromString(const std::string& yamlText, const std::string& path,
                                const ChoiceNames& choices) {
  LoadedBatch result;
  const Reader reader(path, result.diagnostics);
  try {
    if (auto root = scene::detail::parseYaml(yamlText, reader))
      result.file = BatchLoader(reader, choices).load(*root);
  } catch (const YAML::Exception& e) {
    reader.error(e.mark, std::string("cannot read the batch file: ") + e.msg);
  }
  if (result.diagnostics.hasErrors()) result.file.reset();
  return result;
}

LoadedBatch loadBatchFile(const std::string& path, const ChoiceNames& choices) {
  LoadedBatch result;
  auto text = scene::detail::readText(path, result.diagnostics, path, YAML::Mark::null_mark(),
                                      "batch file");
  if (!text) return result;
  return loadBatchFromString(*text, path, choices);
}

}  // namespace tasp::batch
