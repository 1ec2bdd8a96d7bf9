#pragma once
#include <CLI/CLI.hpp>
#include <filesystem>
#include <functional>

#include "cli_context.h"

namespace ves::cli {

// Each adds its subcommand; `result` receives the exit code when it runs.
void addRunCommand(CLI::App& app, CliContext& ctx, int& result);
void addValidateCommand(CLI::App& app, CliContext& ctx, int& result);
void addPluginsCommand(CLI::App& app, CliContext& ctx, int& result);
void addBenchCommand(CLI::App& app, CliContext& ctx, int& result);
void addCtlCommand(CLI::App& app, CliContext& ctx, int& result);
void addSessionCommand(CLI::App& app, CliContext& ctx, int& result);
void addBenchCtl(CLI::App& bench, int& result);
void addBenchSoak(CLI::App& bench, CliContext& ctx, int& result);
void addBenchScale(CLI::App& bench, CliContext& ctx, int& result);
void addBenchCosts(CLI::App& bench, CliContext& ctx, int& result);
// Ms to read a checkpoint's text (with validation), build its world and restore it.
double restoreMs(CliContext& ctx, const std::string& text, const std::filesystem::path& directory);
void addSweepCommand(CLI::App& app, CliContext& ctx, int& result);
void addReportCommand(CLI::App& app, CliContext& ctx, int& result);
void addWebCommand(CLI::App& app, CliContext& ctx, int& result);

// Runs f, turning the errors users can cause into one line and an exit code.
int guarded(const std::function<int()>& f);

}  // namespace ves::cli
