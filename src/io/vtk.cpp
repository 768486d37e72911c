#include "io/vtk.hpp"

#include <bit>
#include <cstdint>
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

namespace qs::io {
namespace {

constexpr const char* kByteOrder = std::endian::native == std::endian::little ? "LittleEndian" : "BigEndian";

std::size_t value_count(const DataArray& a) {
  return std::visit([](const auto& v) { return v.size(); }, a.values);
}
std::size_t value_bytes(const DataArray& a) {
  return std::visit([](const auto& v) { return v.size() * sizeof(typename std::decay_t<decltype(v)>::value_type); }, a.values);
}
const char* type_name(const DataArray& a) {
  switch (a.values.index()) {
    case 0: return "Float64";
    case 1: return "Float32";
    default: return "Int32";
  }
}

// The XML of a file and the blocks of its appended section, in order.
struct Layout {
  std::string head;  // up to and including the '_' that opens the appended data
  std::vector<std::pair<const void*, std::uint64_t>> blocks;
  std::uintmax_t bytes() const {
    std::uintmax_t n = head.size() + kTail.size();
    for (const auto& b : blocks) n += sizeof(std::uint64_t) + b.second;
    return n;
  }
  static inline const std::string kTail = "\n  </AppendedData>\n</VTKFile>\n";
};

void add_array(Layout& L, std::string& xml, std::uint64_t& offset, const DataArray& a, std::size_t points,
               const std::string& indent) {
  if ((a.components != 1 && a.components != 3) || value_count(a) != points * std::size_t(a.components))
    throw std::runtime_error(fmt::format("vtk array '{}': {} values for {} points of {} components", a.name,
                                         value_count(a), points, a.components));
  xml += fmt::format("{}<DataArray type=\"{}\" Name=\"{}\" NumberOfComponents=\"{}\" format=\"appended\" offset=\"{}\"/>\n",
                     indent, type_name(a), a.name, a.components, offset);
  const void* data = std::visit([](const auto& v) { return static_cast<const void*>(v.data()); }, a.values);
  L.blocks.emplace_back(data, value_bytes(a));
  offset += sizeof(std::uint64_t) + value_bytes(a);
}

std::string file_open(const char* type) {
  return fmt::format("<?xml version=\"1.0\"?>\n<VTKFile type=\"{}\" version=\"1.0\" byte_order=\"{}\" header_type=\"UInt64\">\n",
                     type, kByteOrder);
}

Layout image_layout(const ImageData& im) {
  Layout L;
  const std::size_t n = std::size_t(im.dims[0]) * std::size_t(im.dims[1]) * std::size_t(im.dims[2]);
  const std::string extent = fmt::format("0 {} 0 {} 0 {}", im.dims[0] - 1, im.dims[1] - 1, im.dims[2] - 1);
  std::string& x = L.head;
  x = file_open("ImageData");
  x += fmt::format("  <ImageData WholeExtent=\"{}\" Origin=\"{:.17g} {:.17g} {:.17g}\" Spacing=\"{:.17g} {:.17g} {:.17g}\">\n",
                   extent, im.origin.x(), im.origin.y(), im.origin.z(), im.spacing, im.spacing, im.spacing);
  x += fmt::format("    <Piece Extent=\"{}\">\n      <PointData>\n", extent);
  std::uint64_t offset = 0;
  for (const auto& a : im.arrays) add_array(L, x, offset, a, n, "        ");
  x += "      </PointData>\n    </Piece>\n  </ImageData>\n  <AppendedData encoding=\"raw\">\n   _";
  return L;
}

// The arrays a PolyData file adds to the caller's (the layout points into them: they must outlive it).
struct PointsData {
  DataArray xyz{"Points", 3, std::vector<double>{}};
  DataArray connectivity{"connectivity", 1, std::vector<int32_t>{}}, offsets{"offsets", 1, std::vector<int32_t>{}};  // a vertex per point
};

Layout points_layout(const std::vector<Vec3>& points, const std::vector<DataArray>& arrays, PointsData& pd) {
  const std::size_t n = points.size();
  auto& xyz = std::get<std::vector<double>>(pd.xyz.values);
  auto& conn = std::get<std::vector<int32_t>>(pd.connectivity.values);
  auto& offs = std::get<std::vector<int32_t>>(pd.offsets.values);
  xyz.resize(3 * n);
  conn.resize(n);
  offs.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    for (int a = 0; a < 3; ++a) xyz[3 * i + std::size_t(a)] = points[i][a];
    conn[i] = int32_t(i);
    offs[i] = int32_t(i + 1);  // the end of point i's cell (VTK XML's offsets)
  }
  Layout L;
  std::string& x = L.head;
  x = file_open("PolyData");
  x += fmt::format("  <PolyData>\n    <Piece NumberOfPoints=\"{}\" NumberOfVerts=\"{}\" NumberOfLines=\"0\" "
                   "NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n      <PointData>\n",
                   n, n);
  std::uint64_t offset = 0;
  for (const auto& a : arrays) add_array(L, x, offset, a, n, "        ");
  x += "      </PointData>\n      <Points>\n";
  add_array(L, x, offset, pd.xyz, n, "        ");
  x += "      </Points>\n      <Verts>\n";
  add_array(L, x, offset, pd.connectivity, n, "        ");
  add_array(L, x, offset, pd.offsets, n, "        ");
  x += "      </Verts>\n    </Piece>\n  </PolyData>\n  <AppendedData encoding=\"raw\">\n   _";
  return L;
}

void write_layout(const std::filesystem::path& path, const Layout& L) {
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary);
  if (!out) throw std::runtime_error("cannot write " + path.string());
  out.write(L.head.data(), std::streamsize(L.head.size()));
  for (const auto& [data, bytes] : L.blocks) {
    const std::uint64_t header = bytes;  // the block's size in bytes, in the file's byte order
    out.write(reinterpret_cast<const char*>(&header), sizeof header);
    out.write(static_cast<const char*>(data), std::streamsize(bytes));
  }
  out.write(Layout::kTail.data(), std::streamsize(Layout::kTail.size()));
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

}  // namespace

std::uintmax_t vti_bytes(const ImageData& image) { return image_layout(image).bytes(); }

std::uintmax_t vtp_bytes(const std::vector<Vec3>& points, const std::vector<DataArray>& arrays) {
  PointsData pd;
  return points_layout(points, arrays, pd).bytes();
}

void write_image_vti(const std::filesystem::path& path, const ImageData& image) { write_layout(path, image_layout(image)); }

void write_points_vtp_binary(const std::filesystem::path& path, const std::vector<Vec3>& points,
                             const std::vector<DataArray>& arrays) {
  PointsData pd;
  write_layout(path, points_layout(points, arrays, pd));
}

void write_pvd(const std::filesystem::path& path, const std::vector<CollectionEntry>& entries) {
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write " + path.string());
  out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n  <Collection>\n";
  for (const auto& e : entries)
    out << fmt::format("    <DataSet timestep=\"{:.17g}\" group=\"\" part=\"0\" file=\"{}\"/>\n", e.time, e.file);
  out << "  </Collection>\n</VTKFile>\n";
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

}  // namespace qs::io
