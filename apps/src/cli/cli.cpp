// SPDX-License-Identifier: MIT
#include "cli/cli.hpp"

#include "cli/commands.hpp"

#include <collmap/core/error.hpp>

#include <CLI/CLI.hpp>

#include <exception>
#include <ostream>
#include <string>
#include <vector>

namespace collmap::cli {

int run(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  CLI::App app{"collmap: collision maps for robots that share a workspace", "collmap"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("collmap 0.1.0"));
  Commands commands(out, err);
  commands.add_to(app);
  try {
    std::vector<std::string> reversed(args.rbegin(), args.rend() - (args.empty() ? 0 : 1));
    app.parse(reversed);
  } catch (const CLI::ParseError& e) {
    // CLI11 checks for a missing subcommand before it refuses unexpected arguments, so a
    // misspelled subcommand would read "A subcommand is required": name it instead.
    const std::vector<std::string> extra = app.remaining(true);
    const bool missing_subcommand = dynamic_cast<const CLI::RequiredError*>(&e) != nullptr &&
                                    std::string(e.what()).find("subcommand") != std::string::npos;
    if (missing_subcommand && !extra.empty() && extra.front().rfind('-', 0) != 0) {
      err << "collmap: unknown subcommand '" << extra.front()
          << "'\nRun with --help for more information.\n";
      return kExitBadInput;
    }
    // Help and version requests are ParseErrors with exit code 0; app.exit prints them (the
    // selected subcommand's help included).
    const int code = app.exit(e, out, err);
    return code == 0 ? kExitDone : kExitBadInput;
  }
  try {
    return commands.run_selected();
  } catch (const InvalidInput& e) {
    err << "collmap: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const IoError& e) {
    err << "collmap: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    err << "collmap: analysis failed: " << e.what() << "\n";
    return kExitFailed;
  }
}

}  // namespace collmap::cli
