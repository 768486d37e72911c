#include <fmt/format.h>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include "app/drivers.hpp"

namespace qs::app {

const Table* RunOutput::table(std::string_view name) const {
  for (const auto& t : tables)
    if (t.name == name) return &t;
  return nullptr;
}

void write_csv(const std::filesystem::path& path, const Table& t) {
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write " + path.string());
  for (std::size_t c = 0; c < t.columns.size(); ++c) out << (c ? "," : "") << t.columns[c];
  out << '\n';
  fmt::memory_buffer line;
  for (const auto& row : t.rows) {
    line.clear();
    for (std::size_t c = 0; c < row.size(); ++c) {
      if (c) line.push_back(',');
      fmt::format_to(std::back_inserter(line), "{:.10g}", row[c]);
    }
    line.push_back('\n');
    out.write(line.data(), std::streamsize(line.size()));
  }
}

Table spheres_table(std::string name, const std::vector<io::SphereRow>& rows) {
  Table t{std::move(name), {"x", "y", "z", "d"}, {}};
  t.rows.reserve(rows.size());
  for (const auto& r : rows) t.rows.push_back({r.x, r.y, r.z, r.d});
  return t;
}

std::vector<io::SphereRow> sphere_rows(const Table& t) {
  std::vector<io::SphereRow> out;
  out.reserve(t.rows.size());
  for (const auto& r : t.rows) out.push_back({r.at(0), r.at(1), r.at(2), r.at(3)});
  return out;
}

}  // namespace qs::app
