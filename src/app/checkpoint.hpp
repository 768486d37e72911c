#pragma once
// The quick condition's checkpoint, out_dir/checkpoint.bin: the deposited grains and, when the run
// got that far, the LBM reference solve's state (populations, step count, stop-rule monitor).
// `quicksand run ... --resume` starts from it: no deposition, and the reference solve continues
// where it stopped, so that the result is the same bits as a run straight through (the later
// stages, a few warm-started solves and the DEM ramp, run again). Written every kEverySeconds
// during the solve, and when SIGINT/SIGTERM ends it; removed when the run completes.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "lbm/steady.hpp"

namespace qs::app {

struct QuickCheckpoint {
  std::string scene_digest;  // the scene as read, overrides included: a resume must match it
  std::vector<double> x, y, z, d;  // grains at rest after the deposition, wrapped
  double deposition_wall_s = 0;
  std::int8_t deposition_converged = -1;  // 1, 0, or -1 for grains from a file (nothing deposited)
  std::optional<lbm::SteadyCheckpoint> reference;  // the reference solve, when started
};

inline constexpr double kCheckpointEverySeconds = 300;

std::filesystem::path checkpoint_path(const std::filesystem::path& out_dir);
// Written to a temporary name and renamed: a checkpoint on disk is always whole.
void write_checkpoint(const std::filesystem::path& out_dir, const QuickCheckpoint& c);
// Throws InputError when the file is missing, truncated, or of another format version.
QuickCheckpoint read_checkpoint(const std::filesystem::path& out_dir);

}  // namespace qs::app
