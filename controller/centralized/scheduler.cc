#include "controller/centralized/scheduler.h"

#include <algorithm>
#include <limits>

#include "controller/ground_team.h"

namespace cobuild::controller {
namespace {

// One scheduler for the whole team. It sees every robot and the whole
// ordering state at once (it needs no partition and no requests): each free
// delivery robot gets the unclaimed part of highest demanding mass, and the
// assembly robot nearest that part places it. The drives, the placements and
// the floor rules are the same as the paper's team (GroundTeam), so a
// comparison of the two measures how work is handed out, nothing else.
// Messages: the scheduler's two assignments per part (to the delivery robot
// and to the assembly robot) and each placement's report back to it.
class Scheduler final : public GroundTeam {
 public:
  using GroundTeam::GroundTeam;

  TeamFigures Figures(const RobotWorld& io) const override {
    TeamFigures f;
    f.availability = mass_.PositiveMassCount();
    std::vector<int> queued(na(), 0);
    for (const DeliveryRobot& d : delivery_) {
      if (d.part >= 0 && d.assembler >= 0) ++queued[d.assembler];
    }
    int busy = 0;
    for (int i = 0; i < na(); ++i) {
      queued[i] += static_cast<int>(assembly_[i].held());
      busy += queued[i] > 0;
      f.robot_mass.push_back(queued[i]);  // the parts on their way to it or held
    }
    f.throughput = std::min(busy, io.team_size(Team::kDelivery));
    f.released_claims = released_claims_;
    return f;
  }

 private:
  void SetUp() override {
    all_.resize(static_cast<std::size_t>(bp_.size()));
    for (PartIndex v = 0; v < bp_.size(); ++v) all_[v] = v;
  }

  // The scheduler's choice for free delivery robot j: the unclaimed part of
  // highest mass (ties to the lower index), for the assembly robot nearest
  // it (ties to fewer parts queued, then the lower index).
  void DeliveryDecide(int j) override {
    DeliveryRobot& d = delivery_[j];
    std::optional<PartIndex> part;
    {
      ScopedTimer timed(times_.ordering_s);
      part = mass_.HighestMassUnclaimed(all_);
    }
    if (!part) {
      CheckDeadlock();
      if (deadlocked_) return;
      blocked_d_[j] = "no part may be delivered now";
      return Retreat(j, Step::kDecide);  // wait by the depot, out of the way
    }
    const Eigen::Vector2d at = bp_.part(*part).position.head<2>();
    if (std::all_of(lost_a_.begin(), lost_a_.end(), [](char lost) { return lost != 0; })) {
      // nobody to deliver to: it waits (the run stops at the stall limit)
      blocked_d_[j] = "every assembly robot is lost: no one to deliver a part to";
      d.next = Step::kDecide;
      return io_->WakeAt(Deliverer(j), io_->now() + kRetry);
    }
    int best = -1;
    double best_d = std::numeric_limits<double>::infinity();
    int best_queued = std::numeric_limits<int>::max();
    for (int i = 0; i < na(); ++i) {
      if (lost_a_[i]) continue;
      int queued = static_cast<int>(assembly_[i].held());
      for (const DeliveryRobot& other : delivery_) queued += other.part >= 0 && other.assembler == i;
      const double dist = (A(i).position - at).norm();
      if (dist < best_d - 1e-9 || (dist < best_d + 1e-9 && queued < best_queued)) {
        best = i;
        best_d = dist;
        best_queued = queued;
      }
    }
    {
      ScopedTimer timed(times_.ordering_s);
      mass_.Claim(*part);
    }
    RecordClaim(*part, best, j);
    d.assembler = best;
    d.part = *part;
    io_->NoteClaim(Deliverer(j), *part);
    io_->CountMessages(2);  // the assignment, to the delivery robot and to the assembly robot
    DeliveryToDepot(j);
  }

  void AfterPlacement(int /*i*/, PartIndex /*v*/) override { io_->CountMessages(1); }  // "placed v" to the scheduler

  std::vector<PartIndex> all_;  // every part, for HighestMassUnclaimed
};

}  // namespace

std::unique_ptr<Controller> MakeScheduler(const models::World& world) { return std::make_unique<Scheduler>(world); }

}  // namespace cobuild::controller
