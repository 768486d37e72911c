#pragma once
// VTK XML PolyData (.vtp, ASCII) for point sets such as grain centres: opens in ParaView
// (Glyph filter, scale by "diameter", to draw the spheres).
#include <filesystem>
#include <string>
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

}  // namespace qs::io
