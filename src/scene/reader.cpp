#include "scene/reader.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <functional>
#include <numeric>
#include <sstream>

#include "core/error.hpp"
#include "core/progress.hpp"

namespace qs::scene {

bool Range::contains(double v) const {
  if (!std::isfinite(v)) return false;
  if (lo_open ? !(v > lo) : !(v >= lo)) return false;
  if (hi_open ? !(v < hi) : !(v <= hi)) return false;
  return true;
}

std::string Range::describe() const {
  const bool has_lo = lo > -1e299, has_hi = hi < 1e299;
  if (has_lo && has_hi)
    return fmt::format("in {}{:g}, {:g}{}", lo_open ? "(" : "[", lo, hi, hi_open ? ")" : "]");
  if (has_lo) return fmt::format("{} {:g}", lo_open ? ">" : ">=", lo);
  if (has_hi) return fmt::format("{} {:g}", hi_open ? "<" : "<=", hi);
  return "finite";
}

Reader Reader::from_file(const std::filesystem::path& path) {
  if (!std::filesystem::exists(path)) throw InputError(fmt::format("{}: scene file not found", path.string()));
  if (std::filesystem::is_directory(path))
    throw InputError(fmt::format("{}: is a folder; give a scene file (TOML), e.g. {}", path.string(),
                                 (path / "scene.toml").string()));
  try {
    auto t = toml::parse_file(path.string());
    return Reader(std::move(t), path.string(), std::filesystem::absolute(path).parent_path());
  } catch (const toml::parse_error& e) {
    throw InputError(fmt::format("{}:{}:{}: {}", path.string(), e.source().begin.line,
                                 e.source().begin.column, e.description()));
  }
}

Reader Reader::from_string(std::string_view text, std::string source) {
  try {
    auto t = toml::parse(text, source);
    return Reader(std::move(t), source, std::filesystem::current_path());
  } catch (const toml::parse_error& e) {
    throw InputError(fmt::format("{}:{}:{}: {}", source, e.source().begin.line,
                                 e.source().begin.column, e.description()));
  }
}

Reader Reader::from_table(toml::table t, std::string source, std::filesystem::path dir) {
  return Reader(std::move(t), std::move(source), std::filesystem::absolute(dir));
}

std::string Reader::text() const {
  std::ostringstream out;
  out << table_;
  return out.str();
}

void Reader::apply_override(const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError(fmt::format("--set '{}': expected key=value", assignment));
  std::string key = assignment.substr(0, eq);
  std::string value = assignment.substr(eq + 1);
  auto trim = [](std::string& s) {
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.erase(s.begin());
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.pop_back();
  };
  trim(key);
  trim(value);
  toml::table parsed;
  try {
    parsed = toml::parse("v = " + value);
  } catch (const toml::parse_error&) {
    parsed = toml::table{{"v", value}};  // a bare word: a string
  }
  // Walk/create the dotted path.
  toml::table* t = &table_;
  std::stringstream ss(key);
  std::string part;
  std::vector<std::string> parts;
  while (std::getline(ss, part, '.')) parts.push_back(part);
  // An empty key or an empty part ("a..b", ".a", "a.") names nothing (found by the fuzzer).
  if (parts.empty() || key.back() == '.' ||
      std::any_of(parts.begin(), parts.end(), [](const std::string& p) { return p.empty(); }))
    throw InputError(fmt::format("--set '{}': expected key=value with a dotted key, e.g. lattice.tau=0.8", assignment));
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    auto* sub = t->get(parts[i]);
    if (!sub) {
      t->insert(parts[i], toml::table{});
      sub = t->get(parts[i]);
    }
    if (!sub->is_table()) throw InputError(fmt::format("--set {}: '{}' is not a table", key, parts[i]));
    t = sub->as_table();
  }
  t->insert_or_assign(parts.back(), *parsed.get("v"));
}

namespace {

std::string unit_suffix(std::string_view unit) { return unit.empty() ? "" : fmt::format(" {}", unit); }

// TOML text of a value: a float always with '.' or an exponent (else it would read as an
// integer), with the shortest digits that read back as the same double.
std::string toml_number(double v) {
  std::string s = fmt::format("{}", v);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";  // 'n': inf, nan
  return s;
}

std::string toml_string(std::string_view v) {
  std::string out = "\"";
  for (const char ch : v) {
    if (ch == '"' || ch == '\\') {
      out += '\\';
      out += ch;
    } else if (static_cast<unsigned char>(ch) < 0x20 || ch == 0x7f) {
      out += fmt::format("\\u{:04x}", static_cast<unsigned>(static_cast<unsigned char>(ch)));
    } else {
      out += ch;
    }
  }
  return out + "\"";
}

std::string toml_numbers(const std::vector<double>& v) {
  std::vector<std::string> parts;
  for (double x : v) parts.push_back(toml_number(x));
  return fmt::format("[{}]", fmt::join(parts, ", "));
}

std::string options_text(const std::vector<std::string>& options) {
  return fmt::format("one of: {}", fmt::join(options, ", "));
}

// The candidate nearest to word, if near enough to be the word it was meant to be: a few edits
// (a third of the word, at least 2) or one containing the other ("viscosity", "kinematic_viscosity").
std::optional<std::string> nearest(std::string_view word, const std::vector<std::string>& candidates) {
  std::optional<std::string> best;
  std::size_t best_d = std::string::npos;
  for (const auto& c : candidates) {
    const std::size_t d = edit_distance(word, c);
    if (d < best_d) {
      best_d = d;
      best = c;
    }
  }
  if (!best) return std::nullopt;
  if (best_d <= std::max<std::size_t>(2, word.size() / 3)) return best;
  for (const auto& c : candidates)
    if (word.size() >= 3 && c.size() >= 3 && (c.find(word) != std::string::npos || word.find(c) != std::string::npos))
      return c;
  return std::nullopt;
}

std::string section_of(std::string_view key) {
  const auto dot = key.rfind('.');
  return dot == std::string_view::npos ? std::string() : std::string(key.substr(0, dot));
}

std::string leaf_of(std::string_view key) {
  const auto dot = key.rfind('.');
  return std::string(dot == std::string_view::npos ? key : key.substr(dot + 1));
}

// Every leaf key of a table ("a.b"), with its line (0 when it has none, e.g. from --set).
void leaves(const toml::table& t, const std::string& prefix, std::vector<std::pair<std::string, int>>& out) {
  for (const auto& [k, v] : t) {
    const std::string full = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
    if (v.is_table())
      leaves(*v.as_table(), full, out);
    else
      out.emplace_back(full, v.source().begin.line);
  }
}

}  // namespace

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  std::iota(row.begin(), row.end(), std::size_t{0});
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

std::string_view Reader::present_name(std::string_view key) const {
  if (table_.at_path(key).node()) return key;
  if (const auto it = aliases_.find(key); it != aliases_.end() && table_.at_path(it->second).node()) return it->second;
  return key;
}

const toml::node* Reader::node(std::string_view key) const {
  used_.insert(std::string(key));
  const std::string_view name = present_name(key);
  if (name != key) {
    used_.insert(std::string(name));
    if (alias_warned_.insert(std::string(name)).second)
      Progress::warn("{}: '{}' is an old name: write '{}' (the old name still works for now)", where(key), name, key);
  }
  return table_.at_path(name).node();
}

bool Reader::has(std::string_view key) const { return table_.at_path(present_name(key)).node() != nullptr; }

std::string Reader::where(std::string_view key) const {
  auto n = table_.at_path(present_name(key)).node();
  if (n && n->source().begin.line > 0) return fmt::format("{}:{}", source_, n->source().begin.line);
  return source_;
}

void Reader::fail(std::string_view key, const std::string& message) const {
  throw InputError(fmt::format("{}: {}: {}", where(key), present_name(key), message));
}

void Reader::alias(std::string_view old_key, std::string_view key) const {
  aliases_[std::string(key)] = std::string(old_key);
  if (table_.at_path(old_key).node() && table_.at_path(key).node())
    throw InputError(fmt::format("{}: {} is the old name of {}: give only {}", where(key), old_key, key, key));
  for (auto& rec : records_)
    if (rec.key == key && std::find(rec.aliases.begin(), rec.aliases.end(), old_key) == rec.aliases.end())
      rec.aliases.emplace_back(old_key);
}

void Reader::record(KeyRecord rec, const Doc& doc) const {
  rec.meaning = std::string(doc.meaning);
  if (!doc.fallback.empty()) rec.fallback = std::string(doc.fallback);
  if (const auto it = aliases_.find(rec.key); it != aliases_.end()) rec.aliases = {it->second};
  for (auto& r : records_)
    if (r.key == rec.key) {
      r = std::move(rec);
      return;
    }
  records_.push_back(std::move(rec));
}

std::optional<double> Reader::optional_number(std::string_view key, std::string_view unit, Range r, Doc doc) const {
  const auto* n = node(key);
  std::optional<double> v;
  if (n) {
    if (auto d = n->value<double>()) v = *d;  // integers convert too
    if (!v || n->is_boolean()) fail(key, fmt::format("expected a number{}", unit_suffix(unit)));
    if (!std::isfinite(*v)) fail(key, fmt::format("must be a finite number{}, {}", unit_suffix(unit), r.describe()));
    if (!r.contains(*v)) fail(key, fmt::format("{:g}{} must be {}", *v, unit_suffix(unit), r.describe()));
  }
  record({std::string(key), "number", std::string(unit), "none", r.describe(), "", v ? toml_number(*v) : "", {}}, doc);
  return v;
}

double Reader::number(std::string_view key, std::string_view unit, Range r, Doc doc) const {
  auto v = optional_number(key, unit, r, doc);
  if (!v) fail(key, fmt::format("missing (a number{}, {})", unit_suffix(unit), r.describe()));
  record({std::string(key), "number", std::string(unit), "required", r.describe(), "", toml_number(*v), {}}, doc);
  return *v;
}

double Reader::number(std::string_view key, double fallback, std::string_view unit, Range r, Doc doc) const {
  auto v = optional_number(key, unit, r, doc);
  const double out = v ? *v : fallback;
  record({std::string(key), "number", std::string(unit), toml_number(fallback), r.describe(), "", toml_number(out), {}},
         doc);
  return out;
}

long long Reader::integer(std::string_view key, long long fallback, Range r, Doc doc) const {
  const auto* n = node(key);
  long long out = fallback;
  if (n) {
    auto v = n->value_exact<int64_t>();
    if (!v) fail(key, "expected an integer");
    if (!r.contains(static_cast<double>(*v))) fail(key, fmt::format("{} must be {}", *v, r.describe()));
    out = *v;
  }
  record({std::string(key), "integer", "", fmt::format("{}", fallback), r.describe(), "", fmt::format("{}", out), {}},
         doc);
  return out;
}

long long Reader::integer(std::string_view key, Range r, Doc doc) const {
  if (!has(key)) {
    used_.insert(std::string(key));
    fail(key, fmt::format("missing (an integer {})", r.describe()));
  }
  const long long v = integer(key, 0, r, doc);
  record({std::string(key), "integer", "", "required", r.describe(), "", fmt::format("{}", v), {}}, doc);
  return v;
}

bool Reader::boolean(std::string_view key, bool fallback, Doc doc) const {
  const auto* n = node(key);
  bool out = fallback;
  if (n) {
    auto v = n->value_exact<bool>();
    if (!v) fail(key, "expected true or false");
    out = *v;
  }
  record({std::string(key), "boolean", "", fallback ? "true" : "false", "", "", out ? "true" : "false", {}}, doc);
  return out;
}

std::string Reader::string(std::string_view key, Doc doc) const {
  const auto* n = node(key);
  if (!n) fail(key, "missing (a string)");
  auto v = n->value_exact<std::string>();
  if (!v) fail(key, "expected a string in quotes");
  record({std::string(key), "string", "", "required", "", "", toml_string(*v), {}}, doc);
  return *v;
}

std::string Reader::string(std::string_view key, std::string fallback, Doc doc) const {
  std::string out = fallback;
  if (!has(key))
    used_.insert(std::string(key));
  else
    out = string(key, doc);
  record({std::string(key), "string", "", toml_string(fallback), "", "", toml_string(out), {}}, doc);
  return out;
}

std::string Reader::choice(std::string_view key, const std::vector<std::string>& options, std::string fallback,
                           Doc doc) const {
  std::string v = string(key, fallback, doc);
  if (std::find(options.begin(), options.end(), v) == options.end())
    fail(key, fmt::format("unknown value '{}' ({})", v, options_text(options)));
  record({std::string(key), "choice", "", toml_string(fallback), options_text(options), "", toml_string(v), {}}, doc);
  return v;
}

std::string Reader::choice(std::string_view key, const std::vector<std::string>& options, Doc doc) const {
  if (!has(key)) {
    used_.insert(std::string(key));
    fail(key, fmt::format("missing ({})", options_text(options)));
  }
  std::string v = choice(key, options, "", doc);
  record({std::string(key), "choice", "", "required", options_text(options), "", toml_string(v), {}}, doc);
  return v;
}

std::vector<double> Reader::numbers(std::string_view key, std::string_view unit, Range r, Doc doc) const {
  const auto* n = node(key);
  std::vector<double> out;
  if (n) {
    const auto* a = n->as_array();
    if (!a) fail(key, "expected an array of numbers");
    for (const auto& e : *a) {
      auto v = e.value<double>();
      if (!v || e.is_boolean()) fail(key, "expected an array of numbers");
      if (!std::isfinite(*v)) fail(key, fmt::format("every element must be a finite number{}", unit_suffix(unit)));
      if (!r.contains(*v)) fail(key, fmt::format("element {:g}{} must be {}", *v, unit_suffix(unit), r.describe()));
      out.push_back(*v);
    }
  }
  record({std::string(key), "array of numbers", std::string(unit), "required", r.describe(), "",
          n ? toml_numbers(out) : "", {}},
         doc);
  return out;
}

std::vector<double> Reader::numbers(std::string_view key, std::vector<double> fallback, std::string_view unit, Range r,
                                    Doc doc) const {
  std::vector<double> out = has(key) ? numbers(key, unit, r, doc) : fallback;
  used_.insert(std::string(key));
  record({std::string(key), "array of numbers", std::string(unit), toml_numbers(fallback), r.describe(), "",
          toml_numbers(out), {}},
         doc);
  return out;
}

std::array<double, 3> Reader::vec3(std::string_view key, std::array<double, 3> fallback, std::string_view unit,
                                   Doc doc) const {
  std::array<double, 3> out = fallback;
  if (!has(key)) {
    used_.insert(std::string(key));
  } else {
    auto v = numbers(key, unit, Range::any(), doc);
    if (v.size() != 3) fail(key, fmt::format("expected three numbers [x, y, z]{}", unit_suffix(unit)));
    out = {v[0], v[1], v[2]};
  }
  record({std::string(key), "[x, y, z]", std::string(unit), toml_numbers({fallback.begin(), fallback.end()}), "", "",
          toml_numbers({out.begin(), out.end()}), {}},
         doc);
  return out;
}

std::filesystem::path Reader::path(std::string_view key, Doc doc) const {
  std::filesystem::path p = string(key, doc);
  p = p.is_absolute() ? p : (dir_ / p).lexically_normal();
  record({std::string(key), "path", "", "required", "relative to the scene's folder", "", toml_string(p.string()), {}},
         doc);
  paths_.push_back(p);
  return p;
}

std::vector<std::filesystem::path> Reader::input_paths() const { return paths_; }

void Reader::set_default(std::string_view key, double value, std::string_view fallback) const {
  for (auto& rec : records_)
    if (rec.key == key) {
      if (!has(key)) rec.value = toml_number(value);
      rec.fallback = std::string(fallback);
    }
}

void Reader::ignore(std::string_view key) const { used_.insert(std::string(key)); }

void Reader::finish() const {
  // Every leaf key must have been read, or lie under a key that was (ignore()).
  std::function<void(const toml::table&, const std::string&)> walk = [&](const toml::table& t,
                                                                          const std::string& prefix) {
    for (const auto& [k, v] : t) {
      std::string full = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
      if (used_.count(full)) continue;
      if (v.is_table()) {
        walk(*v.as_table(), full);
        continue;
      }
      const int line = v.source().begin.line;
      const std::string at = line > 0 ? fmt::format("{}:{}", source_, line) : source_;
      if (known_) {
        std::string key = full, old;
        if (const auto a = known_->alias_of.find(full); a != known_->alias_of.end()) {
          old = full;
          key = a->second;
        }
        if (const auto c = known_->condition.find(key); c != known_->condition.end())
          throw InputError(fmt::format("{}: {}{}: not used by this scene{}", at, full,
                                       old.empty() ? "" : fmt::format(" (the old name of {})", key),
                                       c->second.empty() ? ""
                                       : old.empty()      ? fmt::format(" (read only {})", c->second)
                                                          : fmt::format(" ({} is read only {})", key, c->second)));
      }
      std::vector<std::string> read(used_.begin(), used_.end());
      const auto near = nearest(full, read);
      throw InputError(fmt::format("{}: unknown key '{}'{}", at, full,
                                   near ? fmt::format(" (did you mean {}?)", *near) : std::string()));
    }
  };
  walk(table_, "");
}

void Reader::check_known(const KnownKeys& known) const {
  known_ = std::make_shared<const KnownKeys>(known);
  std::vector<std::pair<std::string, int>> all;
  leaves(table_, "", all);
  // The first unknown one in the file's order (keys from --set, without a line, last).
  std::stable_sort(all.begin(), all.end(), [](const auto& a, const auto& b) {
    return (a.second > 0 ? a.second : 1 << 30) < (b.second > 0 ? b.second : 1 << 30);
  });
  std::vector<std::string> keys, sections;
  for (const auto& [k, c] : known.condition) keys.push_back(k);
  for (const auto& [k, c] : known.alias_of) keys.push_back(k);
  for (const auto& k : keys)
    if (const auto s = section_of(k); !s.empty() && std::find(sections.begin(), sections.end(), s) == sections.end())
      sections.push_back(s);
  for (const auto& [key, line] : all) {
    if (known.condition.count(key) || known.alias_of.count(key)) continue;
    const std::string at = line > 0 ? fmt::format("{}:{}", source_, line) : source_;
    const std::string sec = section_of(key), leaf = leaf_of(key);
    std::vector<std::string> in_section;
    for (const auto& k : keys)
      if (section_of(k) == sec) in_section.push_back(leaf_of(k));
    if (!sec.empty() && in_section.empty()) {
      const auto near = nearest(sec, sections);
      const auto* header = table_.at_path(sec).node();  // the [section] line, when it has one
      const int hl = header ? header->source().begin.line : 0;
      throw InputError(fmt::format("{}: unknown section '[{}]' ({})", hl > 0 ? fmt::format("{}:{}", source_, hl) : at, sec,
                                   near ? fmt::format("did you mean [{}]?", *near)
                                        : fmt::format("the sections: {}", fmt::join(sections, ", "))));
    }
    std::string hint;
    if (const auto near = nearest(leaf, in_section)) {
      hint = fmt::format("did you mean {}{}?", sec.empty() ? "" : sec + ".", *near);
    } else {
      for (const auto& k : keys)  // the right key in another section
        if (leaf_of(k) == leaf) hint = fmt::format("did you mean {}?", k);
      if (hint.empty())
        hint = sec.empty() ? fmt::format("the top-level keys: {}", fmt::join(in_section, ", "))
                           : fmt::format("the keys of [{}]: {}", sec, fmt::join(in_section, ", "));
    }
    throw InputError(fmt::format("{}: unknown key '{}' ({})", at, key, hint));
  }
}

std::string Reader::resolved_toml(const std::string& header) const {
  std::vector<std::string> sections{""};
  for (const auto& r : records_)
    if (const auto s = section_of(r.key); std::find(sections.begin(), sections.end(), s) == sections.end())
      sections.push_back(s);
  std::string out = header;
  for (const auto& s : sections) {
    std::string body;
    for (const auto& r : records_)
      if (section_of(r.key) == s && !r.value.empty()) body += fmt::format("{} = {}\n", leaf_of(r.key), r.value);
    if (body.empty()) continue;
    if (!s.empty()) out += fmt::format("\n[{}]\n", s);
    out += body;
  }
  return out;
}

}  // namespace qs::scene
