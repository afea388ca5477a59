// The cobuild command-line tool (SPEC §8).
#include <cstdio>
#include <exception>
#include <string>

#include "cli/commands.h"
#include "models/error.h"

namespace {

using cobuild::cli::Args;

struct Command {
  const char* name;
  int (*run)(const Args&);
};

}  // namespace

int main(int argc, char** argv) {
  Args args(argv + 1, argv + argc);
  const Command commands[] = {
      {"run", cobuild::cli::Run},
      {"validate", cobuild::cli::Validate},
      {"inspect", cobuild::cli::Inspect},
      {"partition", cobuild::cli::Partition},
      {"sweep", cobuild::cli::Sweep},
      {"plot", cobuild::cli::Plot},
      {"render", cobuild::cli::Render},
      {"generate", cobuild::cli::Generate},
      {"derive", cobuild::cli::Derive},
  };
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    std::fputs(cobuild::cli::HelpText("").c_str(), stdout);
    return args.empty() ? cobuild::cli::kBadInput : cobuild::cli::kOk;
  }
  if (args[0] == "--version") {
    std::printf("cobuild %s\n", COBUILD_VERSION);
    return cobuild::cli::kOk;
  }
  for (const Command& command : commands) {
    if (args[0] != command.name) continue;
    const Args rest(args.begin() + 1, args.end());
    for (const auto& a : rest) {
      if (a == "--help" || a == "-h") {
        std::fputs(cobuild::cli::HelpText(command.name).c_str(), stdout);
        return cobuild::cli::kOk;
      }
    }
    try {
      return command.run(rest);
    } catch (const cobuild::models::InputError& e) {
      std::fprintf(stderr, "%s\n", e.what());
      return cobuild::cli::kBadInput;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "cobuild: internal error: %s\n", e.what());
      return cobuild::cli::kInternal;
    }
  }
  std::fprintf(stderr, "cobuild: error: unknown command '%s' (try 'cobuild --help')\n", args[0].c_str());
  return cobuild::cli::kBadInput;
}
