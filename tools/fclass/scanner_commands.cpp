#include "tools/fclass/scanner_commands.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace fclass::cli {

const std::vector<ScannerCommand>& scannerCommands() {
  static const std::vector<ScannerCommand> commands = {
      {"scan", "Scan a mesh file standing on a floor with a virtual range sensor; write a PCD"},
      {"synth", "Generate scans of procedural objects from YAML recipes, with manifest.csv"},
  };
  return commands;
}

const ScannerCommand& scannerCommand(const std::string& name) {
  for (const ScannerCommand& c : scannerCommands())
    if (name == c.name) return c;
  throw std::logic_error("no scanner command '" + name + "'");
}

std::string scannerHelperPath() {
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ((ec ? std::filesystem::path(".") : self.parent_path()) / "fclass-scanner").string();
}

void addScannerCommandStub(CLI::App& app, const ScannerCommand& command, char** argv) {
  CLI::App* cmd = app.add_subcommand(command.name, command.description);
  // Everything after the command name goes to the helper untouched, --help included.
  cmd->set_help_flag();
  cmd->prefix_command();
  cmd->allow_extras();
  cmd->callback([argv, name = std::string(command.name)] {
    const std::string helper = scannerHelperPath();
    execv(helper.c_str(), argv);
    const std::string why = std::strerror(errno);
    throw std::runtime_error("the " + name + " command runs " + helper +
                             ", which failed to start: " + why);
  });
}

}  // namespace fclass::cli
