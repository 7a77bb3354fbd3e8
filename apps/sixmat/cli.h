// Command-line plumbing shared by the subcommands: options, exit codes, paths.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "exit_codes.h"
#include "sixmat/world_limits.h"

namespace sixmat::cli {

// The statuses of support/exit_codes.h, which maps failures to them.
enum Exit : int { kOk = kExitOk, kRuntimeFailure = kExitRuntimeFailure, kBadInput = kExitBadInput, kInterrupted = kExitInterrupted };

/// Thrown for bad command-line use; main prints it with the usage hint (exit 2).
struct UsageError {
  std::string message;
};

/// The long option of a short one (-h help, -q quiet, -o out, -n steps,
/// -t threads, -p plugin-path, -s set), where there is one.
std::optional<std::string> short_option(char c);

/// One subcommand's options: `--name value` and `--flag`, plus positionals;
/// the short forms of short_option where the command has the long one.
/// -h or --help anywhere sets the help flag and nothing else.
class Args {
 public:
  /// value_options take a value; flag_options do not. Unknown options are a UsageError.
  Args(const std::vector<std::string>& argv, const std::vector<std::string>& value_options,
       const std::vector<std::string>& flag_options);
  bool flag(const std::string& name) const { return flags_.count(name) != 0; }
  std::optional<std::string> value(const std::string& name) const;
  /// Every value given for a repeatable option, in order.
  std::vector<std::string> values(const std::string& name) const;
  const std::vector<std::string>& positionals() const { return positionals_; }
  /// The `--set KEY=VALUE` overrides in order (a UsageError for one without '=').
  std::vector<std::pair<std::string, std::string>> overrides() const;
  /// A whole number in [lo, hi] or a UsageError naming the option.
  std::optional<long long> integer(const std::string& name, long long lo, long long hi) const;
  /// --threads, checked as every door checks a thread count (support/thread_count.h).
  std::optional<int> threads() const;

 private:
  std::multimap<std::string, std::string> values_;
  std::map<std::string, bool> flags_;
  std::vector<std::string> positionals_;
};

/// A path the world file or user asked to write, resolved against `out_dir`.
/// Absolute paths and '..' are refused unless allow_any (a UsageError-like
/// message is returned through the exception type std::invalid_argument).
std::filesystem::path output_path(const std::filesystem::path& out_dir, const std::string& requested,
                                  bool allow_any);

/// Writes `text` to `file` atomically: a temporary file, fsync, rename.
void write_file_atomically(const std::filesystem::path& file, const std::string& text);

int run_command(const std::vector<std::string>& args);
int resume_command(const std::vector<std::string>& args);
int check_command(const std::vector<std::string>& args);
int plugins_command(const std::vector<std::string>& args);
int render_command(const std::vector<std::string>& args);
int view_command(const std::vector<std::string>& args);
int serve_command(const std::vector<std::string>& args);
int sweep_command(const std::vector<std::string>& args);

/// The help line of --set, shared by the commands that take it.
inline constexpr const char* kSetHelp =
    "  --set KEY=VALUE     set a key of the world file (repeatable), by its path:\n"
    "                      simulation.time_step=0.005, entity.roller.position=[1,9,12],\n"
    "                      entity.roller.position.0=38, entity.worm.jitter.seed=7,\n"
    "                      terrain.0.size=[60,60]; checked and reported as the file's keys\n";
int conform_command(const std::vector<std::string>& args);
int new_plugin_command(const std::vector<std::string>& args);

}  // namespace sixmat::cli
