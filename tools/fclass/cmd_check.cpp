// `fclass check [PATH …]`: the same validation as the fclass-check program.
#include <memory>

#include "tools/fclass/commands.h"
#include "tools/fclass/model_check.h"

namespace fclass::cli {

void addCheckCommand(CLI::App& app) {
  auto options = std::make_shared<CheckOptions>();
  CLI::App* cmd = app.add_subcommand("check", "validate class and design-pattern files");
  addCheckOptions(*cmd, *options);
  cmd->callback([options] {
    const int code = runCheck(*options);
    if (code != 0) throw CLI::RuntimeError(code);
  });
}

}  // namespace fclass::cli
