// `pasim tune-pid`: the gains of one PID loop of a scenario by Differential Evolution
// on simulated runs, with the thesis's capsize penalty, next to the Ziegler-Nichols
// gains from the loop's ultimate gain (thesis 3.5.6; docs/tuning.md).
#pragma once

#include <memory>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace pasim::apps {

struct TunePidOptions;

class TunePidCommand {
 public:
  // Adds the subcommand to `app`; `plugin_dirs` are read when it runs.
  TunePidCommand(CLI::App& app, const std::vector<std::string>& plugin_dirs);
  ~TunePidCommand();
  bool selected() const;
  // Runs it: exit code 0, or throws ConfigError (exit 1 in main).
  int run() const;

 private:
  CLI::App* subcommand_ = nullptr;
  const std::vector<std::string>& plugin_dirs_;
  std::unique_ptr<TunePidOptions> options_;
};

}  // namespace pasim::apps
