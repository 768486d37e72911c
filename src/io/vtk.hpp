#pragma once
// VTK XML files for ParaView (and VisIt, vtkXML*Reader):
//   write_points_vtp: PolyData points, ASCII (a packing's grains.vtp).
//   write_points_vtp_binary, write_image_vti: PolyData points and ImageData lattices with their
//     arrays in one binary appended block, raw encoding (no base64, no compression), UInt64
//     block headers, the machine's byte order declared (byte_order), so a file is its size in
//     values plus a few hundred bytes of XML.
//   write_pvd: a collection of such files with a time value each (a ParaView time series).
// Draw the grains with the Glyph filter (sphere, scale by "diameter" or "radius", factor 1).
#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <variant>
#include <vector>

#include "core/types.hpp"

namespace qs::io {

struct PointField {
  std::string name;
  int components = 1;          // 1 (scalar) or 3 (vector)
  std::vector<double> values;  // components * points values, point-major
};

// Throws std::runtime_error if a field's size does not match or the file cannot be written.
void write_points_vtp(const std::filesystem::path& path, const std::vector<Vec3>& points,
                      const std::vector<PointField>& fields);

// A binary array: components values per point, point-major.
struct DataArray {
  std::string name;
  int components = 1;
  std::variant<std::vector<double>, std::vector<float>, std::vector<int32_t>> values;
};

// Point arrays on a regular lattice of dims[0] x dims[1] x dims[2] nodes (x fastest), node
// (0, 0, 0) at origin, spacing the same along every axis (m).
struct ImageData {
  std::array<int, 3> dims{0, 0, 0};
  Vec3 origin = Vec3::Zero();
  double spacing = 0;
  std::vector<DataArray> arrays;
};

// The file sizes the writers below will write, in bytes (exact): for the size said before writing.
std::uintmax_t vti_bytes(const ImageData& image);
std::uintmax_t vtp_bytes(const std::vector<Vec3>& points, const std::vector<DataArray>& arrays);

// Throw std::runtime_error on an array whose size does not match, or a file that cannot be written.
void write_image_vti(const std::filesystem::path& path, const ImageData& image);
void write_points_vtp_binary(const std::filesystem::path& path, const std::vector<Vec3>& points,
                             const std::vector<DataArray>& arrays);

struct CollectionEntry {
  double time = 0;   // the time value ParaView shows (e.g. the hydraulic gradient)
  std::string file;  // relative to the .pvd's folder
};
void write_pvd(const std::filesystem::path& path, const std::vector<CollectionEntry>& entries);

}  // namespace qs::io
