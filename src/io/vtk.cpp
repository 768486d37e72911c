#include "io/vtk.hpp"

#include <fmt/format.h>
#include <fstream>
#include <stdexcept>

namespace qs::io {

void write_points_vtp(const std::filesystem::path& path, const std::vector<Vec3>& points,
                      const std::vector<PointField>& fields) {
  const std::size_t n = points.size();
  for (const auto& f : fields)
    if ((f.components != 1 && f.components != 3) || f.values.size() != n * static_cast<std::size_t>(f.components))
      throw std::runtime_error("vtp field '" + f.name + "': size does not match the points");
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write " + path.string());
  out << "<?xml version=\"1.0\"?>\n"
         "<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n  <PolyData>\n";
  out << fmt::format("    <Piece NumberOfPoints=\"{}\" NumberOfVerts=\"{}\" NumberOfLines=\"0\" "
                     "NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n",
                     n, n);
  out << "      <PointData>\n";
  for (const auto& f : fields) {
    out << fmt::format("        <DataArray type=\"Float64\" Name=\"{}\" NumberOfComponents=\"{}\" format=\"ascii\">\n",
                       f.name, f.components);
    for (std::size_t i = 0; i < f.values.size(); ++i)
      out << fmt::format("{:.9g}{}", f.values[i], (i + 1) % 6 == 0 ? "\n" : " ");
    out << "\n        </DataArray>\n";
  }
  out << "      </PointData>\n      <Points>\n"
         "        <DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (const auto& p : points) out << fmt::format("{:.17g} {:.17g} {:.17g}\n", p.x(), p.y(), p.z());
  out << "        </DataArray>\n      </Points>\n      <Verts>\n"
         "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (std::size_t i = 0; i < n; ++i) out << i << ((i + 1) % 12 == 0 ? "\n" : " ");
  out << "\n        </DataArray>\n        <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  for (std::size_t i = 0; i < n; ++i) out << i + 1 << ((i + 1) % 12 == 0 ? "\n" : " ");
  out << "\n        </DataArray>\n      </Verts>\n    </Piece>\n  </PolyData>\n</VTKFile>\n";
}

}  // namespace qs::io
