#pragma once

#include <string>
#include <vector>

namespace cobuild::cli {

/// Exit codes (SPEC §8).
enum ExitCode : int { kOk = 0, kFailed = 1, kBadInput = 2, kInternal = 3 };

using Args = std::vector<std::string>;

/// `cobuild validate BLUEPRINT|WORLD [--report FILE.json]`.
int Validate(const Args& args);
/// `cobuild run WORLD [--assembly N] [--delivery M] [--seed S] [--ordering mass|uniform] ...`.
int Run(const Args& args);
/// `cobuild render RUNLOG [--world WORLD] [--frames DIR] [--movie FILE.mp4] ...`.
int Render(const Args& args);
/// `cobuild generate NAME [--size N] [--layers L] [-o FILE]`.
int Generate(const Args& args);
int Derive(const Args& args);
/// `cobuild sweep WORLD [--assembly A-B] [--delivery A-B] [--seeds A-B] [--orderings ...] [--index K] ...`.
int Sweep(const Args& args);
/// `cobuild plot DIR [--output DIR2] [--svg]`: a sweep directory's plots.
int Plot(const Args& args);
/// `cobuild inspect BLUEPRINT [--placed ID,ID,...] [--json]`.
int Inspect(const Args& args);

/// `cobuild partition [--points FILE.csv | --random N --dist uniform|gauss --sets K] --robots R ...`.
int Partition(const Args& args);

/// The help text of a command, or of the tool for "".
std::string HelpText(const std::string& command);

}  // namespace cobuild::cli
