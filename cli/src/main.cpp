// The marsupial executable: parses the command line and maps failures to exit statuses.
#include <exception>
#include <iostream>
#include <sstream>
#include <string>

#include <CLI/CLI.hpp>

#include "marsupial/cli/command.hpp"
#include "marsupial/cli/commands.hpp"
#include "marsupial/mission/input_error.hpp"

namespace {

constexpr const char* kVersion = MARSUPIAL_VERSION;

int BadInput(const std::string& message) {
  std::cerr << "marsupial: error: " << message << "\n";
  return static_cast<int>(marsupial::cli::ExitCode::kBadInput);
}

// CLI11's parse errors in the form of every other input error: `<flag> = <value>: <rule>`.
std::string ParseErrorLine(const CLI::ParseError& error) {
  std::string text = error.what();
  if (dynamic_cast<const CLI::RequiredError*>(&error) != nullptr) {
    const auto at = text.find(" is required");
    if (at != std::string::npos) return text.substr(0, at) + ": is required";
  }
  if (dynamic_cast<const CLI::ExtrasError*>(&error) != nullptr) {
    // CLI11 lists the extras; the first flag among them is the one to name.
    const auto colon = text.find(": ");
    std::istringstream extras(colon == std::string::npos ? text : text.substr(colon + 2));
    std::string first;
    for (std::string word; extras >> word;) {
      if (first.empty()) first = word;
      if (word.starts_with("-")) return word + ": unknown flag (see --help)";
    }
    return first + ": unexpected argument (see --help)";
  }
  return text;
}

}  // namespace

// An exception from setting up the commands is a bug of this program, not bad input: it ends the
// process.
// NOLINTNEXTLINE(bugprone-exception-escape): as said above.
int main(int argc, char** argv) {
  using marsupial::cli::ExitCode;
  CLI::App app{"marsupial: plan, simulate and evaluate tethered UAV-UGV robots", "marsupial"};
  app.set_version_flag("--version", std::string("marsupial ") + kVersion);
  app.require_subcommand(1);
  app.fallthrough(false);

  marsupial::cli::CommandStatus status;
  marsupial::cli::AddCatenaryCommand(app, status);
  marsupial::cli::AddMapCommand(app, status);
  marsupial::cli::AddSimulateCommand(app, status);
  marsupial::cli::AddPlanCommand(app, status);
  marsupial::cli::AddCampaignCommand(app, status);
  marsupial::cli::AddVerifyCommand(app, status);
  marsupial::cli::AddRunCommand(app, status);
  marsupial::cli::AddEvaluateCommand(app, status);

  marsupial::cli::InstallStopHandlers();
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    return BadInput(ParseErrorLine(e));
  } catch (const marsupial::InputError& e) {
    return BadInput(e.what());
  } catch (const std::exception& e) {
    return BadInput(e.what());
  } catch (...) {
    return BadInput("unexpected failure (not a standard exception)");
  }
  if (marsupial::cli::StopRequested()) return static_cast<int>(marsupial::cli::StopExitCode());
  return static_cast<int>(status.code);
}
