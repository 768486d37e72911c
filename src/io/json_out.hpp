#pragma once
#include <filesystem>
#include <nlohmann/json.hpp>

namespace qs::io {
using Json = nlohmann::ordered_json;

// Writes pretty JSON. Throws std::runtime_error naming the key if any number is NaN or Inf:
// a result file never carries a non-finite value.
void write_json(const std::filesystem::path& path, const Json& j);
}  // namespace qs::io
