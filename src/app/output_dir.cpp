#include "app/output_dir.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <fstream>
#include <stdexcept>

#include "core/error.hpp"

namespace qs::app {
namespace {

namespace fs = std::filesystem;

// What runs wrote before folders had a manifest (and what every run writes): a folder holding one
// of these without a manifest still holds an earlier run's results.
const std::vector<std::string>& legacy_names() {
  static const std::vector<std::string> n{"result.json", kResolvedScene, "profile.csv", "forces.csv",
                                          "stress.csv",  "spheres.csv",         "initial_spheres.csv", "grains.vtp"};
  return n;
}

// A manifest line names a file inside the folder: relative, without "..".
bool inside(const std::string& name) {
  const fs::path p(name);
  if (name.empty() || p.is_absolute()) return false;
  return std::none_of(p.begin(), p.end(), [](const fs::path& part) { return part == ".."; });
}

fs::path temporary(const fs::path& file) {
  std::string name = file.filename().string();
  name.insert(0, 1, '.');  // (not "." + name: GCC 12's -Wrestrict false positive, bug 105329)
  name += ".tmp";
  return file.parent_path() / name;
}

// Every name quicksand may have written in dir, present or not.
std::vector<std::string> candidates(const fs::path& dir) {
  std::vector<std::string> names = legacy_names();
  std::ifstream in(dir / kManifest);
  for (std::string line; std::getline(in, line);)
    if (inside(line) && std::find(names.begin(), names.end(), line) == names.end()) names.push_back(line);
  return names;
}

}  // namespace

std::vector<std::string> owned_files(const fs::path& dir) {
  std::vector<std::string> present;
  for (const auto& n : candidates(dir)) {
    std::error_code ec;
    if (fs::is_regular_file(dir / n, ec)) present.push_back(n);
  }
  return present;
}

OutputDir::OutputDir(fs::path dir, bool overwrite, const std::vector<fs::path>& inputs) : dir_(std::move(dir)) {
  const std::vector<std::string> old = owned_files(dir_);
  std::error_code ec;
  const bool results = std::any_of(old.begin(), old.end(), [](const std::string& n) { return n != kResolvedScene; });
  if (results && !overwrite) {
    std::vector<std::string> shown(old.begin(), old.begin() + std::ptrdiff_t(std::min<std::size_t>(old.size(), 4)));
    if (old.size() > shown.size()) shown.push_back("...");
    throw InputError(fmt::format("--out {}: holds another run's files ({}); pass --overwrite to replace them "
                                 "(only quicksand's files are deleted), or choose another folder",
                                 dir_.string(), fmt::join(shown, ", ")));
  }
  for (const auto& n : old)
    for (const auto& in : inputs)
      if (fs::exists(in, ec) && fs::equivalent(dir_ / n, in, ec))
        throw InputError(fmt::format("--out {}: {} is this scene's input ({}); choose another folder", dir_.string(), n,
                                     in.string()));
  for (const auto& n : candidates(dir_)) {  // the files, and what a killed run left half-written
    fs::remove(dir_ / n, ec);
    fs::remove(temporary(dir_ / n), ec);
  }
  fs::remove(dir_ / kManifest, ec);
  fs::create_directories(dir_);
}

void OutputDir::save_manifest() const {
  const fs::path p = dir_ / kManifest, tmp = temporary(p);
  {
    std::ofstream out(tmp);
    for (const auto& f : files_) out << f << '\n';
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
  }
  fs::rename(tmp, p);
}

void OutputDir::write(const std::string& name, const std::function<void(const fs::path&)>& write) {
  if (!inside(name)) throw std::logic_error("output file outside the folder: " + name);
  const fs::path target = dir_ / name, tmp = temporary(target);
  fs::create_directories(target.parent_path());
  // Listed before it exists: a run killed half-way still leaves only files that --overwrite deletes.
  if (std::find(files_.begin(), files_.end(), name) == files_.end()) {
    files_.push_back(name);
    save_manifest();
  }
  write(tmp);
  fs::rename(tmp, target);
}

}  // namespace qs::app
