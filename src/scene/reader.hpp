#pragma once
// A TOML table with validation: every accessor names the dotted key, the value, the unit and the
// accepted range in its InputError; finish() rejects keys nobody asked for (typos). Every accessor
// also records what it was asked (unit, default, range, a line of meaning) and the value it gave:
// the key reference (scene/catalog.hpp) and scene.resolved.toml are made from those records.
#include <array>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include <toml++/toml.h>

namespace qs::scene {

struct Range {
  double lo = -1e300, hi = 1e300;
  bool lo_open = false, hi_open = false;  // open: the bound itself is refused
  static Range positive() { return {0.0, 1e300, true, false}; }
  static Range non_negative() { return {0.0, 1e300, false, false}; }
  static Range above(double v) { return {v, 1e300, true, false}; }
  static Range closed(double a, double b) { return {a, b, false, false}; }
  static Range half_open(double a, double b) { return {a, b, false, true}; }  // [a, b)
  static Range any() { return {}; }
  bool contains(double v) const;
  std::string describe() const;
};

// What a key means, next to the call that reads it. fallback: how the default is described
// when it is not a constant (e.g. "geometry.width"); empty: the default value itself is shown.
struct Doc {
  std::string_view meaning;
  std::string_view fallback = {};
};

// One key as a reader asked for it.
struct KeyRecord {
  std::string key;
  std::string type;      // number, integer, boolean, string, choice, path, [x, y, z], array of numbers
  std::string unit;
  std::string fallback;  // the default as TOML text, or "required", or "" (absent: not used)
  std::string range;     // Range::describe() or "one of: a, b"
  std::string meaning;
  std::string value;     // TOML text of the value used; empty when absent and without default
  std::vector<std::string> aliases;  // old names that still work (with a warning)
};

// What the key reference knows about a kind's keys (scene/catalog.hpp fills it in): every key,
// the old names, and when a key is read (e.g. only with geometry.type = "channel").
struct KnownKeys {
  std::map<std::string, std::string> condition;  // key -> "" (always) or the condition
  std::map<std::string, std::string> alias_of;   // old name -> key
};

class Reader {
 public:
  // Parses a file; a syntax error becomes InputError "file:line:col: message". Relative paths in
  // the scene resolve against the file's folder (made absolute).
  static Reader from_file(const std::filesystem::path& path);
  static Reader from_string(std::string_view text, std::string source = "<string>");
  // An already built table (e.g. the Python module's dict scene); relative paths resolve against dir.
  static Reader from_table(toml::table t, std::string source, std::filesystem::path dir);

  // --set key=value: value is parsed as a TOML value (number, string in quotes, bool, array);
  // a bare word that is not valid TOML is taken as a string.
  void apply_override(const std::string& assignment);

  bool has(std::string_view key) const;
  double number(std::string_view key, std::string_view unit, Range r, Doc doc = {}) const;
  double number(std::string_view key, double fallback, std::string_view unit, Range r, Doc doc = {}) const;
  std::optional<double> optional_number(std::string_view key, std::string_view unit, Range r, Doc doc = {}) const;
  long long integer(std::string_view key, long long fallback, Range r, Doc doc = {}) const;
  long long integer(std::string_view key, Range r, Doc doc = {}) const;
  bool boolean(std::string_view key, bool fallback, Doc doc = {}) const;
  std::string string(std::string_view key, Doc doc = {}) const;
  std::string string(std::string_view key, std::string fallback, Doc doc = {}) const;
  std::string choice(std::string_view key, const std::vector<std::string>& options, std::string fallback,
                     Doc doc = {}) const;
  std::string choice(std::string_view key, const std::vector<std::string>& options, Doc doc = {}) const;
  std::array<double, 3> vec3(std::string_view key, std::array<double, 3> fallback, std::string_view unit,
                             Doc doc = {}) const;
  // Absent: empty (required: the caller checks the size), or the fallback.
  std::vector<double> numbers(std::string_view key, std::string_view unit, Range r, Doc doc = {}) const;
  std::vector<double> numbers(std::string_view key, std::vector<double> fallback, std::string_view unit, Range r,
                              Doc doc = {}) const;
  // A path relative to the scene file's folder.
  std::filesystem::path path(std::string_view key, Doc doc = {}) const;

  // old_key is an earlier name of key: it is read in key's place with a warning naming key (and
  // both at once are refused). Call before reading key.
  void alias(std::string_view old_key, std::string_view key) const;

  // A default that depends on keys read after the key: when the scene does not give key, its
  // record takes value (scene.resolved.toml writes it); fallback describes the default.
  void set_default(std::string_view key, double value, std::string_view fallback) const;

  // Marks a whole table as read (for kinds that ignore it) and checks for unknown keys.
  void ignore(std::string_view key) const;
  // Every key of the scene must have been read: an unknown one is refused, naming the nearest
  // key read (or, with known keys set, saying when the key is used).
  void finish() const;
  // Refuses keys and sections that the kind does not know (before any is read, so that a typo is
  // reported as one rather than as the missing key it hides), naming the nearest valid one.
  void check_known(const KnownKeys& known) const;

  const std::string& source() const { return source_; }
  // The table as read, overrides applied, as TOML text (what a checkpoint is matched against).
  std::string text() const;
  std::string where(std::string_view key) const;  // "file:line" of a key, or the file
  [[noreturn]] void fail(std::string_view key, const std::string& message) const;

  // The keys asked for, in the order first asked, with the values used.
  const std::vector<KeyRecord>& records() const { return records_; }
  // The scene as it was used: every key read, with its value (defaults included), as TOML that
  // runs as is. header: comment lines put on top.
  std::string resolved_toml(const std::string& header = "") const;
  // The files the scene names (path keys), resolved.
  std::vector<std::filesystem::path> input_paths() const;

 private:
  Reader(toml::table t, std::string source, std::filesystem::path dir)
      : table_(std::move(t)), source_(std::move(source)), dir_(std::move(dir)) {}
  const toml::node* node(std::string_view key) const;
  std::string_view present_name(std::string_view key) const;  // key, or its old name if only that is given
  void record(KeyRecord rec, const Doc& doc) const;
  toml::table table_;
  std::string source_;
  std::filesystem::path dir_;
  mutable std::set<std::string> used_;
  mutable std::vector<KeyRecord> records_;
  mutable std::map<std::string, std::string, std::less<>> aliases_;  // key -> old name
  mutable std::set<std::string> alias_warned_;
  mutable std::vector<std::filesystem::path> paths_;
  mutable std::shared_ptr<const KnownKeys> known_;
};

// Levenshtein distance (insertions, deletions, substitutions), for "did you mean".
std::size_t edit_distance(std::string_view a, std::string_view b);

}  // namespace qs::scene
