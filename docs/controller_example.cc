// A controller of your own, in a program of your own (docs/CONTROLLERS.md).
// The tests build and run it (tests/CMakeLists.txt: docs.controller_example).
//
// "nearest-first": every free delivery robot fetches the placeable part
// nearest the depot, and the assembly robots take the parts in turn. It
// reuses the team of ground robots (controller/ground_team.h) for the
// drives, the handovers, the placements and the floor rules, and decides
// only how work is handed out, as the paper's team and the centralized
// scheduler do. Like them, it sees the world only through RobotWorld.
#include <cstdio>
#include <limits>
#include <memory>

#include "controller/ground_team.h"
#include "engine/run.h"
#include "models/error.h"
#include "models/load.h"

namespace {

using namespace cobuild::controller;

class NearestFirst final : public GroundTeam {
 public:
  using GroundTeam::GroundTeam;

  TeamFigures Figures(const RobotWorld&) const override {
    TeamFigures f;
    f.availability = mass_.PositiveMassCount();
    f.robot_mass.assign(na(), 0.0);
    return f;
  }

 private:
  void DeliveryDecide(int j) override {
    std::optional<PartIndex> best;
    double best_distance = std::numeric_limits<double>::infinity();
    for (PartIndex v = 0; v < bp_.size(); ++v) {
      // a positive demanding mass: its Gp parents are placed and placing it shuts nothing in
      if (mass_.status(v) != PartStatus::kUnplaced || !mass_.Mass(v).is_positive()) continue;
      const double d = (bp_.part(v).position.head<2>() - map_.depot).norm();
      if (d < best_distance) {
        best = v;
        best_distance = d;
      }
    }
    if (!best) {
      CheckDeadlock();  // the blueprint itself blocks every part: the run ends, saying why
      if (deadlocked_) return;
      return Retreat(j, Step::kDecide);  // nothing to fetch now: wait by the depot
    }
    mass_.Claim(*best);
    delivery_[j].assembler = next_++ % na();
    RecordClaim(*best, delivery_[j].assembler, j);  // released if a robot is lost (README "Faults")
    delivery_[j].part = *best;
    io_->NoteClaim(Deliverer(j), *best);
    DeliveryToDepot(j);  // then the team's loop: load, drive to the assembly robot, hand over
  }

  int next_{0};
};

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: controller_example WORLD\n");
    return 2;
  }
  RegisterController("nearest-first",
                     [](const cobuild::models::World& world) { return std::make_unique<NearestFirst>(world); });
  try {
    const cobuild::models::World world = cobuild::models::LoadWorldOrBlueprintFile(argv[1]);
    cobuild::engine::RunOptions options;
    options.controller = "nearest-first";
    const cobuild::engine::RunReport report = cobuild::engine::RunConstruction(world, options);
    std::printf("%s\n", cobuild::engine::RunSummary(report).c_str());
    return report.ok() ? 0 : 1;
  } catch (const cobuild::models::InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
}
