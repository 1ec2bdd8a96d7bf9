#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>

#include "cli_checks.h"
#include "commands.h"
#include "ves/open/document_error.h"

namespace ves::cli {

int guarded(const std::function<int()>& f) {
  try {
    return f();
  } catch (const open::DocumentError& e) {
    std::cerr << "ves: " << e.what() << "\n";
    return kBadInput;
  } catch (const std::exception& e) {
    std::cerr << "ves: " << e.what() << "\n";
    return kFailure;
  }
}

namespace {
// What a command printed must have reached its reader: a full disk or a
// closed pipe behind standard output is a failure, not a success.
int checkedStandardOutput(int result) {
  std::cout.flush();
  if (std::fflush(stdout) != 0 || std::ferror(stdout) || !std::cout) {
    const int err = errno;
    std::cerr << "ves: standard output: write failed (" << std::strerror(err ? err : EIO) << ")\n";
    return result == kOk ? kFailure : result;
  }
  return result;
}
}  // namespace

}  // namespace ves::cli

int main(int argc, char** argv) {
  using namespace ves::cli;
  CLI::App app{"VES: virtual engineering for self-organising swarms"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("ves ") + VES_VERSION);
  CliContext ctx;
  int result = kOk;
  addRunCommand(app, ctx, result);
  addValidateCommand(app, ctx, result);
  addPluginsCommand(app, ctx, result);
  addBenchCommand(app, ctx, result);
  addCtlCommand(app, ctx, result);
  addSessionCommand(app, ctx, result);
  addSweepCommand(app, ctx, result);
  addReportCommand(app, ctx, result);
  addWebCommand(app, ctx, result);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    if (const std::string unknown = unknownCommand(app, argc, argv); !unknown.empty()) {
      std::cerr << "ves: " << unknown << "\n";
      return kBadInput;
    }
    std::cerr << "ves: " << e.what() << " (ves --help)\n";
    return kBadInput;
  }
  return checkedStandardOutput(result);
}
