#include "io/json_out.hpp"

#include <cmath>
#include <fstream>
#include <stdexcept>
#include <string>

namespace qs::io {
namespace {
void check_finite(const Json& j, const std::string& where) {
  if (j.is_number_float()) {
    if (!std::isfinite(j.get<double>()))
      throw std::runtime_error("non-finite value in result at '" + where + "'");
  } else if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it)
      check_finite(it.value(), where.empty() ? it.key() : where + "." + it.key());
  } else if (j.is_array()) {
    for (std::size_t i = 0; i < j.size(); ++i) check_finite(j[i], where + "[" + std::to_string(i) + "]");
  }
}
}  // namespace

void write_json(const std::filesystem::path& path, const Json& j) {
  check_finite(j, "");
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write " + path.string());
  out << j.dump(2) << '\n';
}
}  // namespace qs::io
