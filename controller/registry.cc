// The controllers by name: the library's own, and those a program registers.
#include <algorithm>
#include <map>

#include "controller/centralized/scheduler.h"
#include "controller/controller.h"
#include "controller/paper/team.h"

namespace cobuild::controller {
namespace {

// The registry of one process: the library's controllers and the ones a
// program adds before it runs (RegisterController).
std::map<std::string, ControllerFactory>& Registry() {
  static std::map<std::string, ControllerFactory> registry{{"paper", MakePaperTeam}, {"centralized", MakeScheduler}};
  return registry;
}

}  // namespace

std::string RobotName(RobotId robot) {
  return (robot.team == Team::kAssembly ? "a" : "d") + std::to_string(robot.index);
}

bool RegisterController(const std::string& name, ControllerFactory factory) {
  return Registry().emplace(name, std::move(factory)).second;
}

std::unique_ptr<Controller> MakeController(const std::string& name, const models::World& world) {
  const auto it = Registry().find(name);
  if (it == Registry().end()) return nullptr;
  return it->second(world);
}

std::vector<std::string> ControllerNames() {
  std::vector<std::string> out;
  for (const auto& [name, factory] : Registry()) out.push_back(name);
  return out;
}

}  // namespace cobuild::controller
