#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fmt/format.h>
#include <string>
#include <vector>

#include "app/drivers.hpp"
#include "core/error.hpp"
#include "core/interrupt.hpp"

namespace {

// The command line as a shell would take it back (result.json's "command").
std::string command_line(int argc, char** argv) {
  std::string out;
  for (int i = 0; i < argc; ++i) {
    std::string a = argv[i];
    const bool plain = !a.empty() && a.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                                         "0123456789_-+=.,/:@%") == std::string::npos;
    if (!plain) {
      std::string q = "'";
      for (char c : a) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
      a = q + "'";
    }
    out += (i ? " " : "") + a;
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"quicksand: DEM-LBM prediction of the quick condition (boiling onset) in sands"};
  app.set_version_flag("--version", "quicksand " + qs::app::build_info());
  app.require_subcommand(1);

  std::string scene_path, out_dir, kind;
  std::vector<std::string> sets;
  bool quiet = false, overwrite = false, markdown = false;
  auto* run = app.add_subcommand("run", "run a scene (kind = flow | packing | quick_condition)");
  run->add_option("scene", scene_path, "scene file (TOML)")->required();
  run->add_option("--out", out_dir, "output folder (default: out/<scene name>)");
  run->add_option("--set", sets, "override a scene value, key=value (repeatable), e.g. lattice.tau=0.8");
  run->add_flag("--quiet", quiet, "no progress lines (warnings and errors still print)");
  double max_memory = 0;
  bool dry_run = false;
  run->add_option("--max-memory", max_memory, "GiB the lattice may take (default: the memory available)")
      ->check(CLI::PositiveNumber);
  bool resume = false;
  run->add_flag("--resume", resume, "continue an interrupted quick condition from the checkpoint in --out");
  run->add_flag("--dry-run", dry_run, "print the lattice, its memory and the estimated steps and time; run nothing");
  run->add_flag("--overwrite", overwrite,
                "replace the files of an earlier run in the output folder (without it such a folder is refused)");
  std::string log_json;
  run->add_option("--log-json", log_json, "write every progress event to FILE, one JSON object a line (stage, step, "
                                          "fraction, eta_s, the line's numbers, time)");
  auto* schemes = app.add_subcommand("schemes", "list the registered collision operators and boundary schemes");
  bool schemes_json = false;
  schemes->add_flag("--json", schemes_json, "each scheme's card as JSON, with its traits and numeric claimed order");
  auto* keys = app.add_subcommand("keys", "list every scene key with its unit, default, range and meaning");
  keys->add_option("kind", kind, "flow | packing | quick_condition (default: all)");
  keys->add_flag("--markdown", markdown, "as docs/scene-reference.md (every kind unless one is given)");
  auto* tmpl = app.add_subcommand("template", "print an annotated scene of a kind that runs as is");
  tmpl->add_option("kind", kind, "flow | packing | quick_condition")->required();

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }

  try {
    if (schemes->parsed()) {
      qs::app::print_schemes(schemes_json);
      return 0;
    }
    qs::install_interrupt_handlers();
    if (keys->parsed()) {
      fmt::print("{}", qs::app::keys(kind, markdown));
      return 0;
    }
    if (tmpl->parsed()) {
      fmt::print("{}", qs::app::scene_template(kind));
      return 0;
    }
    auto reader = qs::scene::Reader::from_file(scene_path);
    for (const auto& s : sets) reader.apply_override(s);
    qs::app::RunOptions opt;
    opt.out_dir = out_dir;  // empty: out/<scene name>
    opt.quiet = quiet;
    opt.max_memory_gib = max_memory;
    opt.dry_run = dry_run;
    opt.resume = resume;
    opt.overwrite = overwrite;
    opt.log_json = log_json;
    opt.scene_path = std::filesystem::absolute(scene_path).lexically_normal().string();
    opt.command = command_line(argc, argv);
    opt.sets = sets;
    qs::app::run_scene(reader, opt);
    return 0;
  } catch (const qs::Interrupted& e) {
    std::fprintf(stderr, "%s: result.json holds what was done (\"complete\": false)\n", e.what());
    return 128 + e.signal();
  } catch (const qs::InputError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  } catch (const qs::DivergenceError& e) {
    std::fprintf(stderr, "diverged: %s\n", e.what());
    return 3;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
}
