#include "command_registry.hpp"

#include <unistd.h>

namespace vl::cli {

std::vector<Command>& commands() {
  static std::vector<Command> all;
  return all;
}

Registration::Registration(std::string name, std::string description, Setup setup) {
  commands().push_back(Command{std::move(name), std::move(description), std::move(setup)});
}

bool stderr_is_terminal() { return ::isatty(STDERR_FILENO) != 0; }

}  // namespace vl::cli
