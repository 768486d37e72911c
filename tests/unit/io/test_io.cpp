// io: the JSON writer refuses a non-finite number (a result file never carries one) and names
// where it is; the spheres CSV reads back bit for bit what it wrote, and refuses bad files by
// file:line.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <limits>

#include "core/error.hpp"
#include "io/json_out.hpp"
#include "io/spheres_csv.hpp"

namespace {

std::filesystem::path scratch(const std::string& name) {
  const auto d = std::filesystem::temp_directory_path() / "qs_test_io";
  std::filesystem::create_directories(d);
  return d / name;
}

TEST(JsonOut, ANonFiniteNumberIsRefusedByItsKey) {
  qs::io::Json j = {{"a", 1.0}, {"b", {{"c", {1.0, std::numeric_limits<double>::quiet_NaN()}}}}};
  try {
    qs::io::write_json(scratch("nan.json"), j);
    FAIL() << "a NaN was written";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("b.c[1]"), std::string::npos) << e.what();
  }
  j["b"]["c"][1] = std::numeric_limits<double>::infinity();
  EXPECT_THROW(qs::io::write_json(scratch("inf.json"), j), std::runtime_error);
  j["b"]["c"][1] = 2.0;
  EXPECT_NO_THROW(qs::io::write_json(scratch("ok.json"), j));
}

TEST(SpheresCsv, ReadsBackBitForBit) {
  const std::vector<qs::io::SphereRow> rows{{1.0 / 3, 2e-4, std::nextafter(1e-3, 1.0), 4.123456789012345e-4},
                                            {0.1 + 0.2, 5e-5, 7.77e-4, 6e-4}};
  const auto p = scratch("spheres.csv");
  qs::io::write_spheres_csv(p, rows);
  const auto back = qs::io::read_spheres_csv(p);
  ASSERT_EQ(back.size(), rows.size());
  for (std::size_t k = 0; k < rows.size(); ++k) {
    EXPECT_EQ(back[k].x, rows[k].x);
    EXPECT_EQ(back[k].y, rows[k].y);
    EXPECT_EQ(back[k].z, rows[k].z);
    EXPECT_EQ(back[k].d, rows[k].d);
  }
}

void write(const std::filesystem::path& p, const std::string& text) { std::ofstream(p) << text; }

TEST(SpheresCsv, BadFilesAreRefusedByFileAndLine) {
  const auto p = scratch("bad.csv");
  auto message = [&](const std::string& text) {
    write(p, text);
    try {
      qs::io::read_spheres_csv(p);
    } catch (const qs::InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message("x,y,z,d\n1,2,3,0.1\n1,2,three,0.1\n").find(":3:"), std::string::npos);
  EXPECT_NE(message("x,y,z,d\n1,2,3,-0.1\n").find(":2:"), std::string::npos);
  EXPECT_NE(message("x,y,z,d\n1,2,3,nan\n").find(":2:"), std::string::npos);
  EXPECT_NE(message("a,b,c,d\n1,2,3,0.1\n").find(":1:"), std::string::npos);
  EXPECT_NE(message("x,y,z,d\n").find("no spheres"), std::string::npos);
  EXPECT_THROW(qs::io::read_spheres_csv(scratch("missing.csv")), qs::InputError);
}

}  // namespace
