#include "io/spheres_csv.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <fstream>
#include <sstream>
#include <string>

#include "core/error.hpp"

namespace qs::io {

std::vector<SphereRow> read_spheres_csv(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw InputError(fmt::format("{}: cannot open spheres file", path.string()));
  std::string line;
  if (!std::getline(in, line)) throw InputError(fmt::format("{}:1: empty spheres file", path.string()));
  {
    std::string h;
    for (char c : line)
      if (c != ' ' && c != '\r') h += c;
    if (h != "x,y,z,d")
      throw InputError(fmt::format("{}:1: header must be 'x,y,z,d', got '{}'", path.string(), line));
  }
  std::vector<SphereRow> out;
  int lineno = 1;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.empty() || line == "\r") continue;
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream ss(line);
    SphereRow r{};
    std::string extra;
    if (!(ss >> r.x >> r.y >> r.z >> r.d) || (ss >> extra))
      throw InputError(fmt::format("{}:{}: expected four numbers x,y,z,d", path.string(), lineno));
    if (!std::isfinite(r.x) || !std::isfinite(r.y) || !std::isfinite(r.z) || !std::isfinite(r.d))
      throw InputError(fmt::format("{}:{}: non-finite value", path.string(), lineno));
    if (!(r.d > 0.0))
      throw InputError(fmt::format("{}:{}: diameter d = {} m must be > 0", path.string(), lineno, r.d));
    out.push_back(r);
  }
  if (out.empty()) throw InputError(fmt::format("{}: no spheres", path.string()));
  return out;
}

void write_spheres_csv(const std::filesystem::path& path, const std::vector<SphereRow>& s) {
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write " + path.string());
  out << "x,y,z,d\n";
  for (const auto& r : s) out << fmt::format("{:.17g},{:.17g},{:.17g},{:.17g}\n", r.x, r.y, r.z, r.d);
}

}  // namespace qs::io
