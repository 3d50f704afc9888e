// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// Loading, include merging and --set overrides (tree.h). Override values are
// parsed by toml++ from a one-line document laid out so that the value's
// line is the override's ordinal and its column is the value's column in the
// "key=value" argument; then a syntax error or a later validation error in
// an override points at the argument the user typed.
#include "scenario/tree.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace debond {

namespace fs = std::filesystem;

namespace {

/// Moves a node of any type into `sink(T&&)`, keeping its source position.
template <class F>
void moveNode(toml::node& n, F&& sink) {
  n.visit([&](auto& concrete) { sink(std::move(concrete)); });
}

/// The identity of an array-of-tables entry for merging, or "" when it has none.
std::string identity(const toml::node& entry) {
  const auto* t = entry.as_table();
  if (!t) return {};
  if (const auto* name = t->get_as<std::string>("name")) return "name:" + name->get();
  if (const auto* groups = t->get_as<toml::array>("groups"); groups && groups->size() == 2) {
    const auto* a = groups->get_as<std::string>(0);
    const auto* b = groups->get_as<std::string>(1);
    if (a && b)
      return "groups:" + std::min(a->get(), b->get()) + "|" + std::max(a->get(), b->get());
  }
  return {};
}

void fillMissing(toml::table& dst, toml::table& src);

// Inline tables are values (a region, a selection): replaced whole, never merged
// key by key, or an ellipse could inherit a rectangle's corners. A table with a
// `shape` is a region however it is written.
bool isMergeable(const toml::table& t) { return !t.is_inline() && !t.contains("shape"); }

// Joins an included array of tables `src` into `dst` (dst wins).
void joinArrays(toml::array& dst, toml::array& src) {
  std::size_t inserted = 0;
  const std::size_t dstCount = dst.size();
  for (auto& entry : src) {
    const std::string id = identity(entry);
    bool merged = false;
    if (!id.empty()) {
      for (std::size_t j = inserted; j < inserted + dstCount; ++j) {
        if (identity(*dst.get(j)) == id) {
          fillMissing(*dst.get(j)->as_table(), *entry.as_table());
          merged = true;
          break;
        }
      }
    }
    if (!merged) {
      moveNode(entry, [&](auto&& n) {
        dst.insert(dst.cbegin() + static_cast<std::ptrdiff_t>(inserted), std::move(n));
      });
      ++inserted;
    }
  }
}

// Moves into `dst` what `src` has and `dst` lacks (dst wins).
void fillMissing(toml::table& dst, toml::table& src) {
  for (auto&& [key, value] : src) {
    toml::node* mine = dst.get(key.str());
    if (!mine) {
      const toml::key k = key;  // a copy keeps the key's source
      moveNode(value, [&](auto&& n) { dst.insert(k, std::move(n)); });
    } else if (mine->is_table() && value.is_table() && isMergeable(*mine->as_table()) &&
               isMergeable(*value.as_table())) {
      fillMissing(*mine->as_table(), *value.as_table());
    } else if (mine->is_array_of_tables() && value.is_array_of_tables()) {
      joinArrays(*mine->as_array(), *value.as_array());
    }
  }
}

// Limits on the shape of a scenario's text, checked before toml++ sees it:
// toml++ recurses once per part of a dotted key and per nested value, and a
// hostile file of tens of thousands of parts would overflow the stack.
constexpr int kMaxKeyParts = 64;  // "a.b.c" has 3
constexpr int kMaxNesting = 128;  // tables, inline tables and arrays, dotted keys included
constexpr std::size_t kMaxScenarioBytes = std::size_t(16) << 20;  // per file

struct TextProblem {
  int line = 0, column = 0;
  std::string message;
};

// Scans TOML text for key paths with more than kMaxKeyParts parts and for
// values nested deeper than kMaxNesting (each [ or { counts one, plus the
// parts of the dotted key it is the value of). Strings and comments are
// skipped; anything malformed is left for toml++ to report.
std::optional<TextProblem> checkTextShape(std::string_view text) {
  int line = 1;
  std::size_t lineStart = 0;  // index of the current line's first character
  int dots = 0;               // dots in the current chain of key parts
  bool inChain = false;       // a chain of bare or quoted key parts is open
  int keyParts = 0;           // parts of the key before the last '=' at this level
  int depth = 0;
  std::vector<int> opened;  // what each open [ or { added to depth
  const auto problem = [&](std::size_t i, std::string message) {
    return TextProblem{line, static_cast<int>(i - lineStart) + 1, std::move(message)};
  };
  const auto newline = [&](std::size_t i) {
    ++line;
    lineStart = i + 1;
  };
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '#') {  // a comment, to the end of the line
      while (i + 1 < text.size() && text[i + 1] != '\n') ++i;
      continue;
    }
    if (c == '"' || c == '\'') {
      // A string: basic or literal, one-line or multi-line (three quotes).
      const bool multi = i + 2 < text.size() && text[i + 1] == c && text[i + 2] == c;
      std::size_t j = i + (multi ? 3 : 1);
      while (j < text.size()) {
        const char d = text[j];
        if (d == '\n' && !multi) break;  // unclosed: toml++ reports it
        if (d == '\n') newline(j);
        if (d == '\\' && c == '"' && j + 1 < text.size()) {
          if (text[j + 1] == '\n') newline(j + 1);
          j += 2;
          continue;
        }
        if (d == c && (!multi || (j + 2 < text.size() && text[j + 1] == c && text[j + 2] == c))) {
          j += multi ? 2 : 0;
          break;
        }
        ++j;
      }
      i = j < text.size() && text[j] == '\n' ? j - 1 : j;
      inChain = true;
      continue;
    }
    if (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-') {
      inChain = true;
      continue;
    }
    if (c == ' ' || c == '\t' || c == '\r') continue;
    if (c == '.' && inChain) {
      ++dots;
      if (dots + 1 > kMaxKeyParts)
        return problem(i, fmt::format("a key path has more than {} parts", kMaxKeyParts));
      if (depth + dots + 1 > kMaxNesting)
        return problem(i, fmt::format("tables and arrays nest deeper than {} levels", kMaxNesting));
      continue;
    }
    const int chainParts = inChain ? dots + 1 : 0;
    inChain = false;
    dots = 0;
    if (c == '\n') {
      newline(i);
      if (opened.empty()) keyParts = 0;
    } else if (c == '=') {
      keyParts = chainParts;
    } else if (c == '[' || c == '{') {
      opened.push_back(keyParts + 1);
      depth += opened.back();
      keyParts = 0;
      if (depth > kMaxNesting)
        return problem(i, fmt::format("tables and arrays nest deeper than {} levels", kMaxNesting));
    } else if (c == ']' || c == '}') {
      if (!opened.empty()) {
        depth -= opened.back();
        opened.pop_back();
      }
      keyParts = 0;
    } else if (c == ',') {
      keyParts = 0;
    }
  }
  return std::nullopt;
}

// Reads at most kMaxScenarioBytes + 1 bytes: a file that grows while it is
// read is still refused as too large.
std::optional<std::string> readText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::string text;
  char chunk[1 << 16];
  while (text.size() <= kMaxScenarioBytes && in.read(chunk, sizeof chunk).gcount() > 0)
    text.append(chunk, static_cast<std::size_t>(in.gcount()));
  if (in.bad()) return std::nullopt;
  return text;
}

fs::path identityPath(const fs::path& p) {
  std::error_code ec;
  fs::path c = fs::weakly_canonical(p, ec);
  return ec ? p.lexically_normal() : c;
}

struct IncludeItem {
  std::string path;
  toml::source_region source;
};

// Loads one file and, recursively, its includes. `chain` is the include chain
// that led here (identity paths), for cycle detection; `display` the chain as written.
std::optional<toml::table> loadFile(const fs::path& path, std::vector<fs::path>& chain,
                                    std::vector<std::string>& display, DiagnosticSink& sink,
                                    const IncludeItem* from, bool allowIncludes) {
  // Regular files only: a device (/dev/zero) or a FIFO would be read forever.
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  const std::string what = from ? "include file" : "scenario file";
  std::string message;
  std::optional<std::string> text;
  if (status.type() == fs::file_type::not_found)
    message = from ? fmt::format("include file '{}' does not exist (looked for '{}')", from->path,
                                 path.string())
                   : fmt::format("scenario file '{}' does not exist", path.string());
  else if (ec)
    message = fmt::format("cannot read {} '{}': {}", what, path.string(), ec.message());
  else if (fs::is_directory(status))
    message = fmt::format("'{}' is a folder, not a scenario file", path.string());
  else if (!fs::is_regular_file(status))
    message = fmt::format(
        "{} '{}' is not a regular file (a device, pipe or socket); only plain "
        "files are read",
        what, path.string());
  else if (const auto size = fs::file_size(path, ec); !ec && size > kMaxScenarioBytes)
    message = fmt::format("{} '{}' has {} bytes; a scenario file may have at most {} MiB", what,
                          path.string(), size, kMaxScenarioBytes >> 20);
  else if (!(text = readText(path)))
    message = fmt::format("cannot read {} '{}'", what, path.string());
  else if (text->size() > kMaxScenarioBytes)
    message = fmt::format("{} '{}' has more than {} MiB; a scenario file may have at most {} MiB",
                          what, path.string(), kMaxScenarioBytes >> 20, kMaxScenarioBytes >> 20);
  if (!message.empty()) {
    if (from)
      sink.add(from->source, "include", message);
    else
      sink.add(Diagnostic{path.string(), 0, 0, "", message});
    return std::nullopt;
  }
  if (const auto problem = checkTextShape(*text)) {
    sink.add(Diagnostic{path.string(), problem->line, problem->column, "", problem->message});
    return std::nullopt;
  }
  toml::table table;
  try {
    table = toml::parse(*text, path.string());
  } catch (const toml::parse_error& e) {
    sink.add(e.source(), "", std::string(e.description()));
    return std::nullopt;
  }

  // The include list: one string or an array of strings, top level only.
  std::vector<IncludeItem> items;
  if (const toml::node* inc = table.get("include")) {
    if (const auto* s = inc->as_string()) {
      items.push_back({s->get(), s->source()});
    } else if (const auto* a = inc->as_array()) {
      for (std::size_t i = 0; i < a->size(); ++i) {
        if (const auto* e = a->get(i)->as_string())
          items.push_back({e->get(), e->source()});
        else
          sink.add(a->get(i)->source(), indexPath("include", i),
                   fmt::format("expected a file name (string), got {}", typeName(*a->get(i))));
      }
    } else {
      sink.add(
          inc->source(), "include",
          fmt::format("expected a file name or an array of file names, got {}", typeName(*inc)));
    }
    table.erase("include");
  }

  // Later includes win over earlier ones, so fill from the last one first.
  for (auto it = items.rbegin(); it != items.rend(); ++it) {
    if (!allowIncludes) {
      sink.add(it->source, "include", fmt::format("includes are not read here ('{}')", it->path));
      continue;
    }
    const fs::path target = fs::path(it->path).is_absolute()
                                ? fs::path(it->path)
                                : (path.parent_path() / it->path).lexically_normal();
    const fs::path id = identityPath(target);
    if (std::find(chain.begin(), chain.end(), id) != chain.end()) {
      std::string cycle;
      for (const std::string& d : display) cycle += d + " -> ";
      sink.add(it->source, "include", "include cycle: " + cycle + target.string());
      continue;
    }
    chain.push_back(id);
    display.push_back(target.string());
    std::optional<toml::table> included =
        loadFile(target, chain, display, sink, &*it, allowIncludes);
    chain.pop_back();
    display.pop_back();
    if (included) fillMissing(table, *included);
  }
  return table;
}

// A one-line TOML document whose value `text` sits at line `ordinal`, column
// `column` (1-based, column >= 3), parsed; the value node is moved out.
std::optional<toml::table> parseAt(int ordinal, int column, const std::string& text,
                                   std::string& error, toml::source_region& errorAt) {
  const std::string doc = std::string(static_cast<std::size_t>(ordinal - 1), '\n') +
                          std::string(static_cast<std::size_t>(column - 3), ' ') + "v=" + text;
  if (const auto problem = checkTextShape(doc)) {
    error = problem->message;
    errorAt.path = std::make_shared<const std::string>(kCommandLine);
    errorAt.begin = {static_cast<toml::source_index>(problem->line),
                     static_cast<toml::source_index>(problem->column)};
    errorAt.end = errorAt.begin;
    return std::nullopt;
  }
  try {
    return toml::parse(doc, std::string_view(kCommandLine));
  } catch (const toml::parse_error& e) {
    error = std::string(e.description());
    errorAt = e.source();
    return std::nullopt;
  }
}

std::string quoteBasic(std::string_view s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

struct PathStep {
  std::string name;
  std::optional<std::size_t> index;
};

// "bonds.rule[1].modulus" -> {bonds}, {rule, 1}, {modulus}; false when malformed.
bool splitKeyPath(std::string_view key, std::vector<PathStep>& steps) {
  std::size_t start = 0;
  while (start <= key.size()) {
    const std::size_t dot = std::min(key.find('.', start), key.size());
    std::string_view part = key.substr(start, dot - start);
    PathStep step;
    if (const std::size_t open = part.find('['); open != std::string_view::npos) {
      if (part.back() != ']' || open + 2 > part.size() - 1) return false;
      const std::string_view digits = part.substr(open + 1, part.size() - open - 2);
      std::size_t index = 0;
      const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), index);
      if (digits.empty() || ec != std::errc() || end != digits.data() + digits.size()) return false;
      step.index = index;
      part = part.substr(0, open);
    }
    if (part.empty() || !std::all_of(part.begin(), part.end(), [](char c) {
          return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
        }))
      return false;
    step.name = std::string(part);
    steps.push_back(std::move(step));
    if (steps.size() > static_cast<std::size_t>(kMaxKeyParts)) return false;
    start = dot + 1;
  }
  return !steps.empty();
}

void applyOne(toml::table& root, const std::string& text, int ordinal, DiagnosticSink& sink) {
  const auto fail = [&](int column, std::string key, std::string message) {
    sink.add(Diagnostic{kCommandLine, ordinal, column, std::move(key), std::move(message)});
  };
  const std::size_t eq = text.find('=');
  std::string_view keyText =
      eq == std::string::npos ? std::string_view(text) : std::string_view(text).substr(0, eq);
  while (!keyText.empty() && keyText.back() == ' ') keyText.remove_suffix(1);
  std::vector<PathStep> steps;
  if (eq == std::string::npos || !splitKeyPath(keyText, steps)) {
    fail(1, std::string(keyText),
         fmt::format("--set expects key=value (key like 'specimen.seed' or "
                     "'bonds.rule[0].modulus'), got '{}'",
                     text));
    return;
  }
  std::size_t valueStart = eq + 1;
  while (valueStart < text.size() && text[valueStart] == ' ') ++valueStart;
  const std::string valueText = text.substr(valueStart);
  const int column = static_cast<int>(valueStart) + 1;
  const std::string key(keyText);

  // The value: a TOML value, or else (when it does not look like one) a bare string.
  std::string error;
  toml::source_region errorAt;
  std::optional<toml::table> doc = parseAt(ordinal, column, valueText, error, errorAt);
  const bool looksLikeToml = !valueText.empty() && std::string_view("[{\"'").find(
                                                       valueText.front()) != std::string_view::npos;
  if (!doc && !looksLikeToml) doc = parseAt(ordinal, column, quoteBasic(valueText), error, errorAt);
  if (!doc) {
    sink.add(errorAt, key, "bad value: " + error);
    return;
  }
  toml::node& value = *doc->get("v");
  const toml::key valueKey(steps.back().name, toml::source_region(value.source()));

  // Walk to the parent table, creating tables (positioned at the override) as needed.
  toml::table* cur = &root;
  std::string walked;
  for (std::size_t s = 0; s + 1 < steps.size(); ++s) {
    const PathStep& step = steps[s];
    walked += (walked.empty() ? "" : ".") + step.name;
    toml::node* n = cur->get(step.name);
    if (!n && !step.index) {
      std::string unused;
      std::optional<toml::table> fresh = parseAt(ordinal, column, "{}", unused, errorAt);
      if (!fresh) return;  // "{}" always parses; no table, no override
      cur->insert(toml::key(step.name, toml::source_region(value.source())),
                  std::move(*fresh->get("v")->as_table()));
      n = cur->get(step.name);
    }
    if (step.index) {
      toml::array* a = n ? n->as_array() : nullptr;
      if (!a || *step.index >= a->size() || !a->get(*step.index)->is_table()) {
        fail(
            1, key,
            a ? fmt::format("'{}' has {} entries; there is no [{}]", walked, a->size(), *step.index)
              : fmt::format("'{}' is not an array of tables", walked));
        return;
      }
      walked += fmt::format("[{}]", *step.index);
      cur = a->get(*step.index)->as_table();
    } else if (n->is_table()) {
      cur = n->as_table();
    } else {
      fail(1, key, fmt::format("'{}' is {}, not a table", walked, typeName(*n)));
      return;
    }
  }
  const PathStep& last = steps.back();
  if (last.index) {
    toml::array* a = cur->get_as<toml::array>(last.name);
    if (!a || *last.index >= a->size()) {
      fail(1, key,
           fmt::format("'{}' has no element [{}]", key.substr(0, key.rfind('[')), *last.index));
      return;
    }
    moveNode(value, [&](auto&& n) {
      a->replace(a->cbegin() + static_cast<std::ptrdiff_t>(*last.index), std::move(n));
    });
  } else {
    cur->erase(last.name);
    moveNode(value, [&](auto&& n) { cur->insert(valueKey, std::move(n)); });
  }
}

}  // namespace

std::optional<toml::table> loadScenarioTree(const std::string& path, DiagnosticSink& sink,
                                            bool allowIncludes) {
  const fs::path top(path);
  std::vector<fs::path> chain{identityPath(top)};
  std::vector<std::string> display{top.string()};
  return loadFile(top, chain, display, sink, nullptr, allowIncludes);
}

void applyOverrides(toml::table& root, const std::vector<std::string>& overrides,
                    DiagnosticSink& sink) {
  for (std::size_t i = 0; i < overrides.size(); ++i)
    applyOne(root, overrides[i], static_cast<int>(i) + 1, sink);
}

}  // namespace debond
