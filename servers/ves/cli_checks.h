#pragma once
// Checks for command-line values, in plain words. CLI11 reads "-5" into an
// unsigned option by wrapping it, and its own range checks print the type's
// limits (a 300-digit bound for "at least 1"); these say what was meant.
#include <CLI/CLI.hpp>
#include <string>

namespace ves::cli {

// A whole number (no sign, no fraction) of at least `min`.
CLI::Validator wholeAtLeast(unsigned long long min);
// A whole number from lo to hi.
CLI::Validator wholeBetween(long long lo, long long hi);
// A real number of at least `min`.
CLI::Validator realAtLeast(double min);

// "unknown command 'runn'; did you mean 'run'?" when args name no subcommand
// where one is required; empty when they do (or the fault is elsewhere).
std::string unknownCommand(const CLI::App& app, int argc, const char* const* argv);

}  // namespace ves::cli
