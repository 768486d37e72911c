#pragma once
#include <filesystem>
#include <vector>

namespace qs::io {

// One sphere of a spheres CSV: centre and diameter, metres.
struct SphereRow {
  double x, y, z, d;
};

// Reads `x,y,z,d` (header line required, metres). Throws InputError naming file:line on a
// missing file, a malformed row, a non-finite value or a non-positive diameter.
std::vector<SphereRow> read_spheres_csv(const std::filesystem::path& path);
// Writes with 17 significant digits so that a read-back is bit-exact.
void write_spheres_csv(const std::filesystem::path& path, const std::vector<SphereRow>& s);

}  // namespace qs::io
