#pragma once
// A TOML table with validation: every accessor names the dotted key, the value, the unit and the
// accepted range in its InputError; finish() rejects keys nobody asked for (typos).
#include <array>
#include <filesystem>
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

class Reader {
 public:
  // Parses a file; a syntax error becomes InputError "file:line:col: message".
  static Reader from_file(const std::filesystem::path& path);
  static Reader from_string(std::string_view text, std::string source = "<string>");
  // An already built table (e.g. the Python module's dict scene); relative paths resolve against dir.
  static Reader from_table(toml::table t, std::string source, std::filesystem::path dir);

  // --set key=value: value is parsed as a TOML value (number, string in quotes, bool, array);
  // a bare word that is not valid TOML is taken as a string.
  void apply_override(const std::string& assignment);

  bool has(std::string_view key) const;
  double number(std::string_view key, std::string_view unit, Range r) const;
  double number(std::string_view key, double fallback, std::string_view unit, Range r) const;
  std::optional<double> optional_number(std::string_view key, std::string_view unit, Range r) const;
  long long integer(std::string_view key, long long fallback, Range r) const;
  long long integer(std::string_view key, Range r) const;
  bool boolean(std::string_view key, bool fallback) const;
  std::string string(std::string_view key) const;
  std::string string(std::string_view key, std::string fallback) const;
  std::string choice(std::string_view key, const std::vector<std::string>& options,
                     std::string fallback) const;
  std::string choice(std::string_view key, const std::vector<std::string>& options) const;
  std::array<double, 3> vec3(std::string_view key, std::array<double, 3> fallback, std::string_view unit) const;
  std::vector<double> numbers(std::string_view key, std::string_view unit, Range r) const;
  // A path relative to the scene file's folder.
  std::filesystem::path path(std::string_view key) const;

  // Marks a whole table as read (for kinds that ignore it) and checks for unknown keys.
  void ignore(std::string_view key) const;
  void finish() const;

  const std::string& source() const { return source_; }
  // The table as read, overrides applied, as TOML text (what a checkpoint is matched against).
  std::string text() const;
  std::string where(std::string_view key) const;  // "file:line" of a key, or the file
  [[noreturn]] void fail(std::string_view key, const std::string& message) const;

 private:
  Reader(toml::table t, std::string source, std::filesystem::path dir)
      : table_(std::move(t)), source_(std::move(source)), dir_(std::move(dir)) {}
  const toml::node* node(std::string_view key) const;
  toml::table table_;
  std::string source_;
  std::filesystem::path dir_;
  mutable std::set<std::string> used_;
};

}  // namespace qs::scene
