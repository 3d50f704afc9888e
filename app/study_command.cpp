// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// `debond study`: a parameter study (docs/studies.md). The study file names
// the runs, as scenario files, named variants of one scenario and a grid of
// --set overrides (their cartesian product); every run is validated with the
// scenario parser before anything is written. The runs are independent
// `debond run` (or `debond tension`, `debond dcb`) processes of this same
// executable, one thread each, as many at a time as there are cores; each
// one's output goes to run.log in its folder. Running the study again skips
// the completed runs, resumes the ones with a checkpoint and starts the rest
// (a DCB has no checkpoint: an unfinished one starts again). At the end it
// writes summary.csv (one row per run) and the overlaid curves, both
// atomically, by scripts/plot_history.py, then runs the study's
// post-processing script, if it names one, on the completed runs.
#include <fcntl.h>
#include <fmt/format.h>
#include <spawn.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <toml++/toml.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <sstream>
#include <thread>

#include "app/commands.h"
#include "io/atomic_file.h"
#include "io/progress.h"
#include "scenario/parse.h"
#include "scenario/reader.h"
#include "scenario/tree.h"

extern char** environ;

namespace debond {

namespace fs = std::filesystem;

namespace {

/// One "key=value" override and where it was written.
struct Override {
  std::string text;
  std::string key, value;  ///< value as the table shows it (strings unquoted)
  Diagnostic where;        ///< file, line, column and key of the study file
};

struct StudyRun {
  std::string name, label;
  std::string scenario;         ///< path as the program opens it
  std::string scenarioDisplay;  ///< as the study file wrote it
  std::vector<Override> sets;
  Diagnostic where;  ///< where the run is defined (for messages)
};

struct PlotSpec {
  std::string file, x;
  std::vector<std::string> y;
  double xscale = 1, yscale = 1;
  std::string xlabel, ylabel, title, out;
  Diagnostic where;
};

struct Study {
  std::string name;
  std::string command = "run";
  std::vector<StudyRun> runs;
  std::vector<PlotSpec> plots;
  std::string post;         ///< post-processing script, as the program opens it; empty: none
  std::string postDisplay;  ///< as the study file wrote it
};

Diagnostic at(const std::string& file, const toml::source_region& r, std::string key) {
  Diagnostic d;
  d.file = r.path ? *r.path : file;
  d.line = int(r.begin.line);
  d.column = int(r.begin.column);
  d.key = std::move(key);
  return d;
}

/// A run name is a folder name: letters, digits and . _ + - =, not
/// starting with a dot.
bool goodName(const std::string& s) {
  if (s.empty() || s.size() > 120 || s[0] == '.') return false;
  return std::all_of(s.begin(), s.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) ||
           std::string_view("._+-=").find(c) != std::string_view::npos;
  });
}

/// The part of a value that goes into a derived run name.
std::string namePart(const std::string& v) {
  std::string out;
  for (char c : v)
    if (std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '+') out += c;
  return out;
}

/// A grid value as --set text (TOML, numbers in their shortest exact form).
std::string tomlText(const toml::node& n) {
  if (const auto* s = n.as_string()) {
    std::string q = "\"";
    for (char c : s->get()) {
      if (c == '"' || c == '\\') q += '\\';
      q += c;
    }
    return q + "\"";
  }
  if (const auto* v = n.as_floating_point()) {
    const double x = v->get();
    if (!std::isfinite(x)) return std::isnan(x) ? "nan" : x > 0 ? "inf" : "-inf";
    std::string t = fmt::format("{}", x);
    if (t.find_first_of(".eE") == std::string::npos) t += ".0";
    return t;
  }
  if (const auto* v = n.as_integer()) return fmt::format("{}", v->get());
  if (const auto* v = n.as_boolean()) return v->get() ? "true" : "false";
  if (const auto* a = n.as_array()) {
    std::string t = "[";
    for (std::size_t i = 0; i < a->size(); ++i) t += (i ? ", " : "") + tomlText(*a->get(i));
    return t + "]";
  }
  std::ostringstream o;
  if (const auto* t = n.as_table()) o << *t;
  return o.str();
}

/// A grid value as --set text, and as a table cell (a string without quotes).
std::pair<std::string, std::string> valueText(const toml::node& n) {
  const std::string t = tomlText(n);
  return {t, n.is_string() ? n.as_string()->get() : t};
}

/// The key of "key=value", trimmed; "" when there is no '='.
std::string overrideKey(const std::string& text) {
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos) return {};
  std::string k = text.substr(0, eq);
  while (!k.empty() && k.back() == ' ') k.pop_back();
  while (!k.empty() && k.front() == ' ') k.erase(k.begin());
  return k;
}

std::string overrideValue(const std::string& text) {
  const std::size_t eq = text.find('=');
  std::string v = eq == std::string::npos ? "" : text.substr(eq + 1);
  while (!v.empty() && v.front() == ' ') v.erase(v.begin());
  if (v.size() >= 2 && (v.front() == '"' || v.front() == '\'') && v.back() == v.front())
    v = v.substr(1, v.size() - 2);
  return v;
}

/// The strings of an array key, each with its position.
std::vector<Override> readSets(TableReader& r, std::string_view key, const std::string& file) {
  std::vector<Override> out;
  const toml::node* n = r.node(key);
  if (!n) return out;
  const auto* a = n->as_array();
  if (!a) {
    r.error(key, fmt::format("expected an array of \"key=value\" strings, got {}", typeName(*n)));
    return out;
  }
  for (std::size_t i = 0; i < a->size(); ++i) {
    const auto* s = a->get(i)->as_string();
    const std::string path = indexPath(r.keyPath(key), i);
    if (!s) {
      r.sink().add(a->get(i)->source(), path,
                   fmt::format("expected a \"key=value\" string, got {}", typeName(*a->get(i))));
      continue;
    }
    Override o;
    o.text = s->get();
    o.key = overrideKey(o.text);
    o.value = overrideValue(o.text);
    o.where = at(file, a->get(i)->source(), path);
    if (o.key.empty()) {
      r.sink().add(a->get(i)->source(), path,
                   fmt::format("expected \"key=value\" (as for --set), got '{}'", o.text));
      continue;
    }
    out.push_back(std::move(o));
  }
  return out;
}

/// A scenario path of the study file: relative to the study file's folder;
/// reported when it is not a file.
bool scenarioPath(TableReader& r, std::string_view key, const fs::path& base, std::string& path,
                  std::string& display) {
  if (!r.text(key, display)) return false;
  const fs::path p = fs::path(display).is_absolute() ? fs::path(display) : base / display;
  std::error_code ec;
  if (!fs::is_regular_file(p, ec)) {
    r.error(key, fmt::format("no scenario file '{}'", p.string()));
    return false;
  }
  path = p.lexically_normal().string();
  return true;
}

std::optional<Study> readStudy(const std::string& file, const std::vector<std::string>& cliSets,
                               DiagnosticSink& sink) {
  std::optional<toml::table> root = loadScenarioTree(file, sink, false);
  if (!root) return std::nullopt;
  const fs::path base = fs::path(file).parent_path();
  Study st;
  TableReader top(sink, *root, "");
  st.name = fs::path(file).stem().string();
  if (top.text("name", st.name) && !goodName(st.name))
    top.error("name", "a study name is a folder name: letters, digits and . _ + - =");
  top.choice<std::string>("command", st.command,
                          {{"run", "run"}, {"tension", "tension"}, {"dcb", "dcb"}});
  // A script run at the end on the completed runs: relative to the study
  // file's folder, as the scenarios are.
  if (top.text("post", st.postDisplay)) {
    const fs::path p =
        fs::path(st.postDisplay).is_absolute() ? fs::path(st.postDisplay) : base / st.postDisplay;
    std::error_code ec;
    if (!fs::is_regular_file(p, ec))
      top.error("post", fmt::format("no post-processing script '{}'", p.string()));
    else
      st.post = p.lexically_normal().string();
  }

  std::vector<Override> common = readSets(top, "set", file);
  for (std::size_t i = 0; i < cliSets.size(); ++i) {
    Override o;
    o.text = cliSets[i];
    o.key = overrideKey(o.text);
    o.value = overrideValue(o.text);
    o.where.file = kCommandLine;
    o.where.line = int(i) + 1;
    o.where.column = 1;
    o.where.key = "--set";
    if (o.key.empty()) {
      o.where.message = fmt::format("expected key=value, got '{}'", o.text);
      sink.add(o.where);
      continue;
    }
    common.push_back(std::move(o));
  }

  // The bases: variants, scenario files, or the one scenario.
  std::string scenario, scenarioDisplay;
  const bool hasScenario = top.has("scenario");
  if (hasScenario) scenarioPath(top, "scenario", base, scenario, scenarioDisplay);
  std::vector<StudyRun> bases;
  if (const toml::node* n = top.node("scenarios")) {
    const auto* a = n->as_array();
    if (!a || a->empty()) {
      top.error("scenarios", "expected a non-empty array of scenario files");
    } else {
      if (hasScenario) top.error("scenarios", "give 'scenario' or 'scenarios', not both");
      for (std::size_t i = 0; i < a->size(); ++i) {
        const std::string path = indexPath("scenarios", i);
        const auto* s = a->get(i)->as_string();
        if (!s) {
          sink.add(a->get(i)->source(), path,
                   fmt::format("expected a file name, got {}", typeName(*a->get(i))));
          continue;
        }
        const fs::path p = fs::path(s->get()).is_absolute() ? fs::path(s->get()) : base / s->get();
        std::error_code ec;
        if (!fs::is_regular_file(p, ec)) {
          sink.add(a->get(i)->source(), path, fmt::format("no scenario file '{}'", p.string()));
          continue;
        }
        StudyRun b;
        b.name = p.stem().string();
        b.scenario = p.lexically_normal().string();
        b.scenarioDisplay = s->get();
        b.where = at(file, a->get(i)->source(), path);
        bases.push_back(std::move(b));
      }
    }
  }
  if (const toml::array* variants = top.array("variant")) {
    if (top.has("scenarios")) top.error("variant", "give 'scenarios' or [[variant]], not both");
    for (std::size_t i = 0; i < variants->size(); ++i) {
      const std::string path = indexPath("variant", i);
      const auto* t = variants->get(i)->as_table();
      if (!t) {
        sink.add(variants->get(i)->source(), path, "expected a table ([[variant]])");
        continue;
      }
      TableReader r(sink, *t, path);
      StudyRun b;
      b.where = at(file, t->source(), path);
      if (r.text("name", b.name, Need::Required) && !goodName(b.name))
        r.error("name", "a run name is a folder name: letters, digits and . _ + - =");
      r.text("label", b.label);
      if (r.has("scenario")) {
        scenarioPath(r, "scenario", base, b.scenario, b.scenarioDisplay);
      } else if (hasScenario) {
        b.scenario = scenario;
        b.scenarioDisplay = scenarioDisplay;
      } else {
        r.error("scenario", "no scenario: give one here or 'scenario' at the top level");
      }
      b.sets = readSets(r, "set", file);
      r.finish();
      bases.push_back(std::move(b));
    }
  } else if (!top.has("scenarios") && hasScenario) {
    StudyRun b;
    b.name = fs::path(scenario).stem().string();
    b.scenario = scenario;
    b.scenarioDisplay = scenarioDisplay;
    b.where = at(file, root->get("scenario")->source(), "scenario");
    bases.push_back(std::move(b));
  }
  if (!hasScenario && !top.has("scenarios") && !top.has("variant"))
    top.error("", "no runs: give 'scenario' (with a [grid] or [[variant]]s) or 'scenarios'");

  // The grid: key -> values; runs are its cartesian product, per base.
  struct Axis {
    std::string key, shortKey;
    std::vector<Override> values;
  };
  std::vector<Axis> axes;
  if (const toml::table* grid = top.subtable("grid")) {
    for (auto&& [k, v] : *grid) {
      Axis ax;
      ax.key = std::string(k.str());
      const std::string path = "grid." + ax.key;
      const auto* a = v.as_array();
      if (!a || a->empty()) {
        sink.add(v.source(), path, "expected a non-empty array of values");
        continue;
      }
      for (std::size_t i = 0; i < a->size(); ++i) {
        const auto [text, shown] = valueText(*a->get(i));
        Override o;
        o.key = ax.key;
        o.text = ax.key + "=" + text;
        o.value = shown;
        o.where = at(file, a->get(i)->source(), indexPath(path, i));
        ax.values.push_back(std::move(o));
      }
      const std::size_t dot = ax.key.rfind('.');
      ax.shortKey = dot == std::string::npos ? ax.key : ax.key.substr(dot + 1);
      axes.push_back(std::move(ax));
    }
  }
  // In the file's order (a TOML table is kept sorted by key).
  std::stable_sort(axes.begin(), axes.end(), [](const Axis& a, const Axis& b) {
    const Diagnostic &p = a.values.front().where, &q = b.values.front().where;
    return std::pair(p.line, p.column) < std::pair(q.line, q.column);
  });
  // Name parts by the last key segment, or the whole key where two share it.
  for (auto& ax : axes)
    for (const auto& other : axes)
      if (&ax != &other && ax.shortKey == other.shortKey) ax.shortKey = namePart(ax.key);

  std::size_t points = 1;
  for (const auto& ax : axes) points *= ax.values.size();
  if (points > 100000) {
    top.error("grid", fmt::format("{} grid points; at most 100000", points));
    points = 0;
  }
  const bool manyBases = bases.size() > 1 || top.has("variant");
  for (const StudyRun& b : bases) {
    for (std::size_t p = 0; p < (axes.empty() ? 1 : points); ++p) {
      StudyRun run = b;
      run.sets = common;
      run.sets.insert(run.sets.end(), b.sets.begin(), b.sets.end());
      // The last axis varies fastest, as in nested loops written in the file's order.
      std::vector<std::size_t> index(axes.size());
      std::size_t rest = p;
      for (std::size_t a = axes.size(); a-- > 0;) {
        index[a] = rest % axes[a].values.size();
        rest /= axes[a].values.size();
      }
      std::string gridName;
      for (std::size_t a = 0; a < axes.size(); ++a) {
        const Axis& ax = axes[a];
        const Override& o = ax.values[index[a]];
        run.sets.push_back(o);
        gridName += (gridName.empty() ? "" : "_") + ax.shortKey + "-" + namePart(o.value);
        if (!manyBases) run.where = o.where;
      }
      if (!gridName.empty()) run.name = manyBases ? run.name + "_" + gridName : gridName;
      if (!gridName.empty() && b.label.empty()) run.label = run.name;
      if (run.label.empty()) run.label = run.name;
      st.runs.push_back(std::move(run));
    }
  }
  std::map<std::string, const StudyRun*> seen;
  for (const StudyRun& r : st.runs) {
    if (!goodName(r.name)) continue;
    auto [it, fresh] = seen.emplace(r.name, &r);
    if (!fresh) {
      Diagnostic d = r.where;
      d.message = fmt::format(
          "two runs named '{}' (the other at line {}); give the runs distinct "
          "names",
          r.name, it->second->where.line);
      sink.add(d);
    }
  }

  // Plots.
  const bool tension = st.command == "tension", dcb = st.command == "dcb";
  auto defaults = [&](PlotSpec& p) {
    p.file = tension ? "tension.csv" : "history.csv";
    p.x = tension ? "strain" : dcb ? "opening_m" : "disp_m";
    p.y = {tension ? "stress_Pa" : dcb ? "force_N" : "force_x_N"};
  };
  if (const toml::array* plots = top.array("plot")) {
    std::set<std::string> outs;
    for (std::size_t i = 0; i < plots->size(); ++i) {
      const std::string path = indexPath("plot", i);
      const auto* t = plots->get(i)->as_table();
      if (!t) {
        sink.add(plots->get(i)->source(), path, "expected a table ([[plot]])");
        continue;
      }
      TableReader r(sink, *t, path);
      PlotSpec p;
      defaults(p);
      p.where = at(file, t->source(), path);
      r.text("file", p.file);
      r.text("x", p.x);
      if (const toml::node* y = r.node("y")) {
        if (y->is_string()) {
          p.y = {y->as_string()->get()};
        } else {
          std::vector<std::string> ys;
          if (r.stringList("y", ys) && !ys.empty())
            p.y = ys;
          else if (ys.empty())
            r.error("y", "expected a column name or a non-empty array of them");
        }
      }
      r.real("xscale", p.xscale, quantity::kNumber, Bounds::any());
      r.real("yscale", p.yscale, quantity::kNumber, Bounds::any());
      r.text("xlabel", p.xlabel);
      r.text("ylabel", p.ylabel);
      r.text("title", p.title);
      p.out = i == 0 ? "curves.png" : fmt::format("curves-{}.png", i + 1);
      if (r.text("out", p.out)) {
        const std::string ext = fs::path(p.out).extension().string();
        if (!goodName(p.out) || (ext != ".png" && ext != ".svg" && ext != ".pdf"))
          r.error("out", "expected a file name ending in .png, .svg or .pdf (no folder)");
      }
      if (!outs.insert(p.out).second) r.error("out", fmt::format("'{}' is drawn twice", p.out));
      r.finish();
      st.plots.push_back(std::move(p));
    }
  } else {
    PlotSpec p;
    defaults(p);
    p.out = "curves.png";
    st.plots.push_back(std::move(p));
  }
  top.finish();
  return st;
}

/// Validates every run's scenario and overrides; the diagnostics of an
/// override point at the study file's line that gave it.
void validateRuns(const Study& st, DiagnosticSink& sink) {
  std::set<std::string> said;
  for (const StudyRun& r : st.runs) {
    std::vector<std::string> texts;
    for (const auto& o : r.sets) texts.push_back(o.text);
    const ParseResult parsed = parseScenario(r.scenario, texts);
    for (const Diagnostic& d : parsed.errors) {
      Diagnostic out = d;
      if (d.file == kCommandLine && d.line >= 1 && std::size_t(d.line) <= r.sets.size()) {
        const Override& o = r.sets[std::size_t(d.line) - 1];
        out = o.where;
        out.key = o.where.key + (d.key.empty() ? "" : " (" + d.key + ")");
        out.message = d.message;
      }
      const std::string text = formatDiagnostic(out);
      if (!said.insert(text).second) continue;  // the same problem in another run
      out.message += fmt::format(" [run '{}']", r.name);
      sink.add(out);
    }
  }
}

enum class Action { Done, Failed, Resume, Start, Restart, Blocked };

struct RunState {
  Action action = Action::Start;
  std::string status;  ///< summary.json's status when there is one
};

std::optional<nlohmann::json> readSummary(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_regular_file(dir / "summary.json", ec)) return std::nullopt;
  try {
    return nlohmann::json::parse(readFile(dir / "summary.json"));
  } catch (const std::exception&) {
    return nlohmann::json::object();
  }
}

RunState inspect(const fs::path& dir, const std::string& command) {
  std::error_code ec;
  RunState s;
  if (!fs::exists(dir, ec)) return s;
  if (!fs::is_directory(dir, ec)) {
    s.action = Action::Blocked;
    s.status = "a file stands where its folder goes";
    return s;
  }
  if (auto sum = readSummary(dir)) {
    s.status = sum->is_object() && (*sum)["status"].is_string()
                   ? (*sum)["status"].get<std::string>()
                   : "unreadable summary.json";
    s.action = s.status == "completed" ? Action::Done : Action::Failed;
  } else if (command == "run" && fs::exists(dir / "checkpoint.dbw", ec)) {
    s.action = Action::Resume;
  } else if (fs::exists(dir / "scenario.toml", ec) || fs::is_empty(dir, ec)) {
    s.action = Action::Restart;  // stopped before its first checkpoint
  } else {
    s.action = Action::Blocked;
    s.status = "the folder exists and is not a run folder";
  }
  return s;
}

/// Starts `argv` with stdin from /dev/null and stdout and stderr to `logFd`
/// (or /dev/null when -1); returns the pid, or -1.
pid_t spawn(const std::vector<std::string>& args, int logFd) {
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  if (logFd >= 0) {
    posix_spawn_file_actions_adddup2(&fa, logFd, 1);
    posix_spawn_file_actions_adddup2(&fa, logFd, 2);
    posix_spawn_file_actions_addclose(&fa, logFd);
  } else {
    posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
  }
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, argv[0], &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  return rc == 0 ? pid : -1;
}

std::string csvCell(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

void flatten(const nlohmann::json& j, const std::string& prefix,
             std::vector<std::pair<std::string, double>>& out) {
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it)
      flatten(it.value(), prefix.empty() ? it.key() : prefix + "." + it.key(), out);
  } else if (j.is_number()) {
    out.emplace_back(prefix, j.get<double>());
  }
}

/// summary.csv: run, scenario, the overrides, status, then every number of
/// summary.json under its dotted key.
std::string summaryTable(const Study& st, const fs::path& dir) {
  std::vector<std::string> keys;
  for (const auto& r : st.runs)
    for (const auto& o : r.sets)
      if (std::find(keys.begin(), keys.end(), o.key) == keys.end()) keys.push_back(o.key);
  std::vector<std::string> numbers;
  std::vector<std::map<std::string, double>> values;
  std::vector<std::string> status;
  for (const auto& r : st.runs) {
    std::vector<std::pair<std::string, double>> flat;
    const auto sum = readSummary(dir / r.name);
    if (sum) flatten(*sum, "", flat);
    std::map<std::string, double> m;
    for (const auto& [k, v] : flat) {
      if (std::find(numbers.begin(), numbers.end(), k) == numbers.end()) numbers.push_back(k);
      m[k] = v;
    }
    values.push_back(std::move(m));
    status.push_back(!sum                           ? "not run"
                     : (*sum)["status"].is_string() ? (*sum)["status"].get<std::string>()
                                                    : "unreadable");
  }
  std::string out = "run,scenario";
  auto cell = [&out](const std::string& v) {
    out += ',';
    out += csvCell(v);
  };
  for (const auto& k : keys) cell(k);
  out += ",status";
  for (const auto& k : numbers) cell(k);
  out += "\n";
  for (std::size_t i = 0; i < st.runs.size(); ++i) {
    const StudyRun& r = st.runs[i];
    out += csvCell(r.name) + "," + csvCell(r.scenarioDisplay);
    for (const auto& k : keys) {
      std::string v;
      for (const auto& o : r.sets)
        if (o.key == k) v = o.value;  // the last one wins, as in the parser
      cell(v);
    }
    cell(status[i]);
    for (const auto& k : numbers) {
      const auto it = values[i].find(k);
      out += it == values[i].end() ? "," : fmt::format(",{}", it->second);
    }
    out += "\n";
  }
  return out;
}

/// Draws one plot into a temporary file and renames it over `out`.
bool drawPlot(const Study& st, const PlotSpec& p, const fs::path& dir, const std::string& srcDir) {
  std::vector<std::string> args{"/usr/bin/python3", srcDir + "/scripts/plot_history.py"};
  std::vector<std::string> labels;
  std::error_code ec;
  for (const auto& r : st.runs)
    if (fs::is_regular_file(dir / r.name / p.file, ec)) {
      args.push_back((dir / r.name / p.file).string());
      labels.push_back(r.label);
    }
  if (labels.empty()) return false;
  for (const auto& l : labels) args.insert(args.end(), {"--label", l});
  args.insert(args.end(), {"--x", p.x});
  for (const auto& y : p.y) args.insert(args.end(), {"--y", y});
  args.insert(args.end(),
              {"--xscale", fmt::format("{}", p.xscale), "--yscale", fmt::format("{}", p.yscale)});
  if (!p.xlabel.empty()) args.insert(args.end(), {"--xlabel", p.xlabel});
  if (!p.ylabel.empty()) args.insert(args.end(), {"--ylabel", p.ylabel});
  if (!p.title.empty()) args.insert(args.end(), {"--title", p.title});
  const fs::path out = dir / p.out;
  const fs::path tmp = dir / ("." + out.stem().string() + ".tmp" + out.extension().string());
  args.insert(args.end(), {"--out", tmp.string()});
  const pid_t pid = spawn(args, 2);
  int status = 0;
  if (pid < 0 || waitpid(pid, &status, 0) < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0 ||
      !fs::is_regular_file(tmp, ec)) {
    fs::remove(tmp, ec);
    return false;
  }
  fs::rename(tmp, out);
  return true;
}

struct Job {
  std::size_t run;
  std::chrono::steady_clock::time_point started;
  fs::path log;  ///< where the log is now
  bool logInFolder = false;
};

/// Moves a log written beside the run folder into it, once the folder is there.
void adoptLog(Job& j, const fs::path& runDir) {
  std::error_code ec;
  if (j.logInFolder || !fs::is_directory(runDir, ec)) return;
  fs::rename(j.log, runDir / "run.log", ec);
  if (!ec) {
    j.log = runDir / "run.log";
    j.logInFolder = true;
  }
}

}  // namespace

int studyCommand(const StudyOptions& opt) {
  DiagnosticSink sink(opt.studyFile);
  std::optional<Study> study = readStudy(opt.studyFile, opt.overrides, sink);
  if (study && sink.empty()) validateRuns(*study, sink);
  if (!sink.empty()) {
    for (const auto& d : sink.list()) fmt::print(stderr, "{}\n", formatDiagnostic(d));
    fmt::print(stderr, "debond: {} problem(s) in the study; nothing was run or written.\n",
               sink.list().size());
    return 2;
  }
  Study& st = *study;
  const fs::path dir = opt.outDir.empty() ? fs::path("runs") / st.name : fs::path(opt.outDir);
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec)) {
    fmt::print(stderr, "debond: '{}' is not a folder; nothing was run or written.\n", dir.string());
    return 2;
  }
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  const std::size_t jobs = opt.jobs > 0 ? std::size_t(opt.jobs) : cores;

  std::vector<RunState> states;
  std::size_t done = 0, resume = 0, start = 0, failedBefore = 0;
  for (const auto& r : st.runs) {
    states.push_back(inspect(dir / r.name, st.command));
    const Action a = states.back().action;
    done += a == Action::Done;
    resume += a == Action::Resume;
    start += a == Action::Start || a == Action::Restart;
    failedBefore += a == Action::Failed || a == Action::Blocked;
  }
  fmt::print(
      "debond study {} ({}): {} runs into {}; {} done earlier, {} to resume, {} to start{}; "
      "{} at a time\n",
      st.name, opt.studyFile, st.runs.size(), dir.string(), done, resume, start,
      failedBefore ? fmt::format(", {} failed earlier", failedBefore) : "",
      std::min(jobs, std::max<std::size_t>(1, resume + start)));

  const std::string exe = [] {
    std::error_code e;
    const fs::path p = fs::read_symlink("/proc/self/exe", e);
    return e ? std::string("debond") : p.string();
  }();
  auto commandOf = [&](std::size_t i) {
    const StudyRun& r = st.runs[i];
    std::vector<std::string> args{exe, "--threads", "1"};
    if (states[i].action == Action::Resume) {
      args.insert(args.end(), {"resume", (dir / r.name).string()});
      return args;
    }
    args.insert(args.end(), {st.command, r.scenario, "-o", (dir / r.name).string()});
    for (const auto& o : r.sets) args.insert(args.end(), {"--set", o.text});
    return args;
  };
  auto quoted = [](const std::vector<std::string>& args) {
    std::string s;
    for (const auto& a : args) {
      const bool plain = a.find_first_of(" \"'[]{}$*?;&|<>()\\") == std::string::npos;
      std::string q;
      for (char c : a) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
      s += (s.empty() ? "" : " ") + (plain ? a : "'" + q + "'");
    }
    return s;
  };
  // The post-processing script's command line: the study folder, then the
  // completed runs' folders (a .py script by /usr/bin/python3, as the plots).
  auto postCommand = [&](bool completedOnly) {
    std::vector<std::string> args;
    if (st.post.empty()) return args;
    if (fs::path(st.post).extension() == ".py") args.push_back("/usr/bin/python3");
    args.insert(args.end(), {st.post, dir.string()});
    for (const auto& r : st.runs)
      if (!completedOnly || inspect(dir / r.name, st.command).action == Action::Done)
        args.push_back((dir / r.name).string());
    return args;
  };
  const char* actionName[] = {"done", "failed", "resume", "start", "restart", "blocked"};

  if (opt.dryRun) {
    for (std::size_t i = 0; i < st.runs.size(); ++i) {
      const Action a = states[i].action;
      std::string what = actionName[int(a)];
      if (a == Action::Failed || a == Action::Blocked) what += " (" + states[i].status + ")";
      fmt::print("  {:<8} {}", what, st.runs[i].name);
      if (a == Action::Resume || a == Action::Start || a == Action::Restart)
        fmt::print(": {}", quoted(commandOf(i)));
      fmt::print("\n");
    }
    for (const auto& p : st.plots)
      fmt::print("  plot     {}: {} of {} vs {}\n", (dir / p.out).string(), fmt::join(p.y, ", "),
                 p.file, p.x);
    fmt::print("  table    {}\n", (dir / "summary.csv").string());
    if (!st.post.empty())
      fmt::print("  post     {} (on the completed runs)\n", quoted(postCommand(false)));
    fmt::print("dry run: nothing was run or written.\n");
    return 0;
  }

  fs::create_directories(dir);
  // One study at a time in a folder. The runs inherit the lock's file, so it
  // stays held while any of them lives, even if the study itself was killed.
  const fs::path lockPath = dir / ".study.lock";
  const int lock = ::open(lockPath.c_str(), O_RDWR | O_CREAT, 0644);
  if (lock < 0) throw std::runtime_error(fmt::format("cannot write {}", lockPath.string()));
  struct CloseLock {
    int fd;
    ~CloseLock() { ::close(fd); }
  } closeLock{lock};
  if (::flock(lock, LOCK_EX | LOCK_NB) != 0) {
    fmt::print(stderr,
               "debond: another study (or a run one started) is working in '{}'; wait for it to "
               "end\n",
               dir.string());
    return 1;
  }
  // Looked at again now that no other study can change them.
  for (std::size_t i = 0; i < st.runs.size(); ++i)
    states[i] = inspect(dir / st.runs[i].name, st.command);
  std::vector<std::size_t> queue;
  for (std::size_t i = 0; i < st.runs.size(); ++i) {
    const Action a = states[i].action;
    if (a == Action::Resume || a == Action::Start || a == Action::Restart) queue.push_back(i);
  }
  std::reverse(queue.begin(), queue.end());  // pop_back takes them in order
  std::map<pid_t, Job> running;
  std::vector<std::pair<std::size_t, std::string>> failures;  // run, log
  for (std::size_t i = 0; i < st.runs.size(); ++i)
    if (states[i].action == Action::Failed || states[i].action == Action::Blocked) {
      const fs::path log = dir / st.runs[i].name / "run.log";
      failures.emplace_back(i,
                            fs::exists(log, ec) ? log.string() : (dir / st.runs[i].name).string());
      fmt::print("  failed earlier  {} ({}); remove its folder to run it again\n", st.runs[i].name,
                 states[i].status);
    }
  std::size_t finished = 0;
  double secondsSum = 0;
  const auto t0 = std::chrono::steady_clock::now();

  auto startJob = [&](std::size_t i) {
    const StudyRun& r = st.runs[i];
    const fs::path runDir = dir / r.name;
    Job j{i, std::chrono::steady_clock::now(), {}, false};
    if (states[i].action == Action::Restart) fs::remove_all(runDir);
    int fd = -1;
    if (states[i].action == Action::Resume) {
      j.log = runDir / "run.log";
      j.logInFolder = true;
      fd = ::open(j.log.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
    } else {
      j.log = dir / (r.name + ".log");
      fd = ::open(j.log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    }
    if (fd < 0) throw std::runtime_error(fmt::format("cannot write {}", j.log.string()));
    const pid_t pid = spawn(commandOf(i), fd);
    ::close(fd);
    if (pid < 0) throw std::runtime_error(fmt::format("cannot start {}", exe));
    fmt::print("  {:<7} {}\n", states[i].action == Action::Resume ? "resume" : "start", r.name);
    std::fflush(stdout);
    running.emplace(pid, std::move(j));
  };

  while (!queue.empty() || !running.empty()) {
    while (running.size() < jobs && !queue.empty()) {
      startJob(queue.back());
      queue.pop_back();
    }
    int status = 0;
    const pid_t pid = waitpid(-1, &status, WNOHANG);
    if (pid == 0 || (pid < 0 && errno == EINTR)) {
      for (auto& [p, j] : running) adoptLog(j, dir / st.runs[j.run].name);
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
      continue;
    }
    if (pid < 0) break;  // no children left (cannot happen while some run)
    auto it = running.find(pid);
    if (it == running.end()) continue;
    Job j = std::move(it->second);
    running.erase(it);
    const StudyRun& r = st.runs[j.run];
    adoptLog(j, dir / r.name);
    const double secs =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - j.started).count();
    ++finished;
    secondsSum += secs;
    const RunState after = inspect(dir / r.name, st.command);
    const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0 && after.action == Action::Done;
    const std::size_t left = queue.size() + running.size();
    const double eta =
        left == 0 ? 0 : secondsSum / double(finished) * double(left) / double(std::min(jobs, left));
    const std::string progress =
        fmt::format("[{}/{} done, {} running{}]", done + finished, st.runs.size(), running.size(),
                    left ? ", ETA " + Progress::formatSeconds(eta) : "");
    if (ok) {
      fmt::print("  done    {} ({})  {}\n", r.name, Progress::formatSeconds(secs), progress);
    } else {
      const std::string why = WIFEXITED(status) ? fmt::format("exit code {}", WEXITSTATUS(status))
                                                : fmt::format("signal {}", WTERMSIG(status));
      fmt::print("  FAILED  {} ({}; log {})  {}\n", r.name, why, j.log.string(), progress);
      failures.emplace_back(j.run, j.log.string());
    }
    std::fflush(stdout);
  }

  writeFileAtomic(dir / "summary.csv", summaryTable(st, dir));
  fmt::print("wrote {}\n", (dir / "summary.csv").string());
  for (const auto& p : st.plots) {
    if (drawPlot(st, p, dir, opt.sourceDir))
      fmt::print("wrote {}\n", (dir / p.out).string());
    else
      fmt::print(stderr, "debond: could not draw {} (no {} or no /usr/bin/python3 matplotlib)\n",
                 (dir / p.out).string(), p.file);
  }
  if (!st.post.empty()) {
    const std::vector<std::string> args = postCommand(true);
    if (args.size() > (args.front() == st.post ? 2u : 3u)) {
      const pid_t pid = spawn(args, 2);
      int status = 0;
      if (pid < 0 || waitpid(pid, &status, 0) < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
        fmt::print(stderr, "debond: the post-processing script failed: {}\n", quoted(args));
      else
        fmt::print("ran {}\n", quoted(args));
    }
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!failures.empty()) {
    fmt::print(stderr, "debond: {} of {} runs failed:\n", failures.size(), st.runs.size());
    for (const auto& [i, log] : failures) fmt::print(stderr, "  {}: {}\n", st.runs[i].name, log);
    return 1;
  }
  fmt::print("study {}: {} runs completed ({} in this call, {})\n", st.name, st.runs.size(),
             finished, Progress::formatSeconds(wall));
  return 0;
}

}  // namespace debond
