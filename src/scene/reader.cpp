#include "scene/reader.hpp"

#include <algorithm>

#include <cmath>
#include <fmt/format.h>
#include <functional>
#include <sstream>

#include "core/error.hpp"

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
    return Reader(std::move(t), path.string(), path.parent_path());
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
  return Reader(std::move(t), std::move(source), std::move(dir));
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

const toml::node* Reader::node(std::string_view key) const {
  used_.insert(std::string(key));
  auto v = table_.at_path(key);
  return v.node();
}

bool Reader::has(std::string_view key) const { return table_.at_path(key).node() != nullptr; }

std::string Reader::where(std::string_view key) const {
  auto n = table_.at_path(key).node();
  if (n && n->source().begin.line > 0) return fmt::format("{}:{}", source_, n->source().begin.line);
  return source_;
}

void Reader::fail(std::string_view key, const std::string& message) const {
  throw InputError(fmt::format("{}: {}: {}", where(key), key, message));
}

namespace {
std::string unit_suffix(std::string_view unit) { return unit.empty() ? "" : fmt::format(" {}", unit); }
}  // namespace

std::optional<double> Reader::optional_number(std::string_view key, std::string_view unit, Range r) const {
  const auto* n = node(key);
  if (!n) return std::nullopt;
  std::optional<double> v;
  if (auto d = n->value<double>()) v = *d;  // integers convert too
  if (!v || n->is_boolean()) fail(key, fmt::format("expected a number{}", unit_suffix(unit)));
  if (!std::isfinite(*v)) fail(key, fmt::format("must be a finite number{}, {}", unit_suffix(unit), r.describe()));
  if (!r.contains(*v)) fail(key, fmt::format("{:g}{} must be {}", *v, unit_suffix(unit), r.describe()));
  return v;
}

double Reader::number(std::string_view key, std::string_view unit, Range r) const {
  auto v = optional_number(key, unit, r);
  if (!v) fail(key, fmt::format("missing (a number{}, {})", unit_suffix(unit), r.describe()));
  return *v;
}

double Reader::number(std::string_view key, double fallback, std::string_view unit, Range r) const {
  auto v = optional_number(key, unit, r);
  return v ? *v : fallback;
}

long long Reader::integer(std::string_view key, long long fallback, Range r) const {
  const auto* n = node(key);
  if (!n) return fallback;
  auto v = n->value_exact<int64_t>();
  if (!v) fail(key, "expected an integer");
  if (!r.contains(static_cast<double>(*v))) fail(key, fmt::format("{} must be {}", *v, r.describe()));
  return *v;
}

long long Reader::integer(std::string_view key, Range r) const {
  if (!has(key)) {
    used_.insert(std::string(key));
    fail(key, fmt::format("missing (an integer {})", r.describe()));
  }
  return integer(key, 0, r);
}

bool Reader::boolean(std::string_view key, bool fallback) const {
  const auto* n = node(key);
  if (!n) return fallback;
  auto v = n->value_exact<bool>();
  if (!v) fail(key, "expected true or false");
  return *v;
}

std::string Reader::string(std::string_view key) const {
  const auto* n = node(key);
  if (!n) fail(key, "missing (a string)");
  auto v = n->value_exact<std::string>();
  if (!v) fail(key, "expected a string in quotes");
  return *v;
}

std::string Reader::string(std::string_view key, std::string fallback) const {
  if (!has(key)) {
    used_.insert(std::string(key));
    return fallback;
  }
  return string(key);
}

std::string Reader::choice(std::string_view key, const std::vector<std::string>& options,
                           std::string fallback) const {
  std::string v = string(key, fallback);
  for (const auto& o : options)
    if (o == v) return v;
  fail(key, fmt::format("unknown value '{}' (one of: {})", v, fmt::join(options, ", ")));
}

std::string Reader::choice(std::string_view key, const std::vector<std::string>& options) const {
  if (!has(key)) {
    used_.insert(std::string(key));
    fail(key, fmt::format("missing (one of: {})", fmt::join(options, ", ")));
  }
  return choice(key, options, "");
}

std::vector<double> Reader::numbers(std::string_view key, std::string_view unit, Range r) const {
  const auto* n = node(key);
  if (!n) return {};
  const auto* a = n->as_array();
  if (!a) fail(key, "expected an array of numbers");
  std::vector<double> out;
  for (const auto& e : *a) {
    auto v = e.value<double>();
    if (!v || e.is_boolean()) fail(key, "expected an array of numbers");
    if (!std::isfinite(*v)) fail(key, fmt::format("every element must be a finite number{}", unit_suffix(unit)));
    if (!r.contains(*v)) fail(key, fmt::format("element {:g}{} must be {}", *v, unit_suffix(unit), r.describe()));
    out.push_back(*v);
  }
  return out;
}

std::array<double, 3> Reader::vec3(std::string_view key, std::array<double, 3> fallback,
                                   std::string_view unit) const {
  if (!has(key)) {
    used_.insert(std::string(key));
    return fallback;
  }
  auto v = numbers(key, unit, Range::any());
  if (v.size() != 3) fail(key, fmt::format("expected three numbers [x, y, z]{}", unit_suffix(unit)));
  return {v[0], v[1], v[2]};
}

std::filesystem::path Reader::path(std::string_view key) const {
  std::filesystem::path p = string(key);
  return p.is_absolute() ? p : dir_ / p;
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
      throw InputError(line > 0 ? fmt::format("{}:{}: unknown key '{}'", source_, line, full)
                                : fmt::format("{}: unknown key '{}'", source_, full));
    }
  };
  walk(table_, "");
}

}  // namespace qs::scene
