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

// The subcommands and what they were given.
struct Args {
  std::string scene_path, out_dir, kind, log_json;
  std::vector<std::string> sets;
  bool quiet = false, overwrite = false, markdown = false, dry_run = false, resume = false, schemes_json = false;
  double max_memory = 0;
  CLI::App *run = nullptr, *schemes = nullptr, *keys = nullptr, *tmpl = nullptr;
};

void define_commands(CLI::App& app, Args& a) {
  app.set_version_flag("--version", "quicksand " + qs::app::build_info());
  app.require_subcommand(1);
  a.run = app.add_subcommand("run", "run a scene (kind = flow | packing | quick_condition)");
  a.run->add_option("scene", a.scene_path, "scene file (TOML)")->required();
  a.run->add_option("--out", a.out_dir, "output folder (default: out/<scene name>)");
  a.run->add_option("--set", a.sets, "override a scene value, key=value (repeatable), e.g. lattice.tau=0.8");
  a.run->add_flag("--quiet", a.quiet, "no progress lines (warnings and errors still print)");
  a.run->add_option("--max-memory", a.max_memory, "GiB the lattice may take (default: the memory available)")
      ->check(CLI::PositiveNumber);
  a.run->add_flag("--resume", a.resume, "continue an interrupted quick condition from the checkpoint in --out");
  a.run->add_flag("--dry-run", a.dry_run, "print the lattice, its memory and the estimated steps and time; run nothing");
  a.run->add_flag("--overwrite", a.overwrite,
                  "replace the files of an earlier run in the output folder (without it such a folder is refused)");
  a.run->add_option("--log-json", a.log_json, "write every progress event to FILE, one JSON object a line (stage, step, "
                                              "fraction, eta_s, the line's numbers, time)");
  a.schemes = app.add_subcommand("schemes", "list the registered collision operators and boundary schemes");
  a.schemes->add_flag("--json", a.schemes_json, "each scheme's card as JSON, with its traits and numeric claimed order");
  a.keys = app.add_subcommand("keys", "list every scene key with its unit, default, range and meaning");
  a.keys->add_option("kind", a.kind, "flow | packing | quick_condition (default: all)");
  a.keys->add_flag("--markdown", a.markdown, "as docs/scene-reference.md (every kind unless one is given)");
  a.tmpl = app.add_subcommand("template", "print an annotated scene of a kind that runs as is");
  a.tmpl->add_option("kind", a.kind, "flow | packing | quick_condition")->required();
}

void run_command(const Args& a, int argc, char** argv) {
  if (a.schemes->parsed()) return qs::app::print_schemes(a.schemes_json);
  qs::install_interrupt_handlers();
  if (a.keys->parsed()) return fmt::print("{}", qs::app::keys(a.kind, a.markdown));
  if (a.tmpl->parsed()) return fmt::print("{}", qs::app::scene_template(a.kind));
  auto reader = qs::scene::Reader::from_file(a.scene_path);
  for (const auto& s : a.sets) reader.apply_override(s);
  qs::app::RunOptions opt;
  opt.out_dir = a.out_dir;  // empty: out/<scene name>
  opt.quiet = a.quiet;
  opt.max_memory_gib = a.max_memory;
  opt.dry_run = a.dry_run;
  opt.resume = a.resume;
  opt.overwrite = a.overwrite;
  opt.log_json = a.log_json;
  opt.scene_path = std::filesystem::absolute(a.scene_path).lexically_normal().string();
  opt.command = command_line(argc, argv);
  opt.sets = a.sets;
  qs::app::run_scene(reader, opt);
}

}  // namespace

// Exit status: 0 done, 2 bad input (or command line), 3 diverged, 128 + signal interrupted, 1 other.
int main(int argc, char** argv) {
  CLI::App app{"quicksand: DEM-LBM prediction of the quick condition (boiling onset) in sands"};
  Args a;
  define_commands(app, a);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  try {
    run_command(a, argc, argv);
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
