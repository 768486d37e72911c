#pragma once
// A run's output folder, which cannot mix two runs: it refuses a folder that holds another run's
// files unless told to overwrite, and then deletes those files first (only the ones quicksand
// wrote: the folder's .quicksand-files list, or the names earlier versions wrote). Each file is
// written under a temporary name and renamed into place, so no file is ever seen half-written.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace qs::app {

inline constexpr const char* kManifest = ".quicksand-files";  // what this folder's run wrote, a name a line
// Written first, when the run starts: alone in a folder it is a run that stopped before any result
// (bad input found late, a crash), which the next run replaces without --overwrite.
inline constexpr const char* kResolvedScene = "scene.resolved.toml";

class OutputDir {
 public:
  // inputs: the scene file and the files it reads; overwriting refuses to delete one of them.
  OutputDir(std::filesystem::path dir, bool overwrite, const std::vector<std::filesystem::path>& inputs);
  const std::filesystem::path& path() const { return dir_; }
  // Writes name (relative to the folder) through write(temporary path), then renames it into place.
  void write(const std::string& name, const std::function<void(const std::filesystem::path&)>& write);
  // The files written so far, in order.
  const std::vector<std::string>& files() const { return files_; }

 private:
  void save_manifest() const;
  std::filesystem::path dir_;
  std::vector<std::string> files_;
};

// The quicksand files in dir: its manifest's entries and the names versions before the manifest
// wrote, those that exist.
std::vector<std::string> owned_files(const std::filesystem::path& dir);

}  // namespace qs::app
