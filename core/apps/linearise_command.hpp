// `pasim linearise`: the linear model of a boat about its static-VPP equilibrium, its
// open-loop modes, and (with --q, --r) a discrete LQR gain file for the lqr autopilot
// (docs/control.md).
#pragma once

#include <memory>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace pasim::apps {

struct LineariseOptions;

class LineariseCommand {
 public:
  // Adds the subcommand to `app`; `plugin_dirs` are read when it runs.
  LineariseCommand(CLI::App& app, const std::vector<std::string>& plugin_dirs);
  ~LineariseCommand();
  bool selected() const;
  // Runs it: exit code 0, or throws ConfigError / LqrError (exit 1 in main).
  int run() const;

 private:
  CLI::App* subcommand_ = nullptr;
  const std::vector<std::string>& plugin_dirs_;
  std::unique_ptr<LineariseOptions> options_;
};

}  // namespace pasim::apps
