#include "controller/paper/team.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>

#include "controller/ground_team.h"
#include "controller/hull_vertex_swap.h"
#include "controller/paper/agents.h"

namespace cobuild::controller {
namespace {

constexpr double kPartitionPeriod = 1.0;  // simulated s between partition rounds
constexpr int kPartitionSteps = 8;        // hull vertex swap rounds per partition round
constexpr double kReplyWait = 1.0;        // s a delivery robot waits for an answer, beyond twice the latency it has seen

class PaperTeam final : public GroundTeam {
 public:
  using GroundTeam::GroundTeam;

  TeamFigures Figures(const RobotWorld& io) const override;

 private:
  void SetUp() override;
  void OnTick() override;
  void DeliveryDecide(int j) override;
  void DeliveryAtAssembler(int j) override;
  void OnMessage(RobotId to, const Message& m) override;
  void Announce(int i) override;
  void AfterPlacement(int i, PartIndex v) override;
  void OnRobotLost(RobotId robot) override;
  int Redirect(int j) override;
  void Answered(int j, const Message& answer);

  std::span<const int> SiteParts(int site) const {
    return {site_parts_.data() + site_start_[site], site_parts_.data() + site_start_[site + 1]};
  }
  double PartitionMass(PartIndex v) const { return PartitionMass(mass_.Mass(v).log2()); }
  double PartitionMass(double log2) const;
  const std::vector<std::pair<int, double>>& SiteMasses();
  void PartitionRound();
  std::int64_t PartitionMessages() const;

  std::vector<DeliveryAgent> choosers_;  // Algorithm 3's choice of each delivery robot
  std::unique_ptr<HullVertexSwap> partition_;
  std::vector<int> site_of_;
  std::size_t site_count_{0};
  std::vector<int> site_start_, site_parts_;  // the parts of site s: site_parts_[site_start_[s] .. site_start_[s + 1])
  std::vector<int> scratch_sites_;           // SiteMasses: the sites whose parts changed
  std::vector<std::pair<int, double>> site_masses_;  // what SiteMasses returned last
  double ref_log2_{0.0};  // the scale of the partition's masses (PartitionMass)
  std::vector<double> scratch_log2_;  // SiteMasses: every part's log2 φ
  PartitionView view_;  // a request's answer: the assembler's parts
  std::vector<double> latency_;  // per delivery robot, the longest a message took to reach it
};

// Algorithm 1: the roster and the partition.
void PaperTeam::SetUp() {
  RobotWorld& io = *io_;
  std::vector<Eigen::Vector3d> poses;
  for (int i = 0; i < na(); ++i) poses.push_back({A(i).position.x(), A(i).position.y(), 0.0});
  for (int j = 0; j < nd(); ++j) choosers_.emplace_back(j, io.seed() * 7919 + static_cast<std::uint64_t>(j));
  latency_.assign(nd(), 0.0);
  // the team's roster: every assembly robot announces itself at deployment
  for (int i = 0; i < na(); ++i) {
    io.Broadcast(Assembler(i), Team::kDelivery, {Message::Kind::kHello, i, -1, -1}, false);
  }
  // the partition space: parts sharing a floor location form one site
  std::vector<Eigen::Vector3d> points;
  for (PartIndex v = 0; v < bp_.size(); ++v) points.push_back(bp_.part(v).position);
  const bool planar = map_.controller.partition_space == models::PartitionSpace::kFloor;
  std::vector<Site> sites = MergeSites(points, std::vector<double>(bp_.size(), 0.0), planar);
  site_of_.assign(bp_.size(), -1);
  site_start_.assign(1, 0);
  for (std::size_t s = 0; s < sites.size(); ++s) {
    for (int v : sites[s].members) {
      site_of_[v] = static_cast<int>(s);
      site_parts_.push_back(v);
    }
    site_start_.push_back(static_cast<int>(site_parts_.size()));
  }
  site_count_ = sites.size();
  for (const auto& [site, mass] : SiteMasses()) sites[site].mass = mass;  // the first call: every site
  PartitionSettings ps;
  ps.planar = planar;
  ps.comm_radius = map_.robots.comm_radius;
  partition_ = std::make_unique<HullVertexSwap>(std::move(sites), poses, ps);
  io.TickAt(0.0);
}

void PaperTeam::OnMessage(RobotId to, const Message& m) {
  if (to.team == Team::kDelivery) {
    const int j = to.index;
    DeliveryAgent& d = choosers_[j];
    latency_[j] = std::max(latency_[j], io_->now() - m.sent_at);
    if (m.kind == Message::Kind::kOffer || m.kind == Message::Kind::kNothing) {
      Message hello = m;  // the answer says where its sender is
      hello.kind = Message::Kind::kHello;
      d.Hear(hello);
      if (delivery_[j].next == Step::kAwaitReply && m.from == delivery_[j].assembler) return Answered(j, m);
      // an answer that came after it gave up: an offer is declined (its claim released)
      if (m.kind == Message::Kind::kOffer) {
        io_->Relay(to, Assembler(m.from), {Message::Kind::kDecline, j, m.from, m.part});
      }
    } else if (m.kind == Message::Kind::kHello || m.kind == Message::Kind::kPlaced) {
      d.Hear(m);
    }
    return;
  }
  if (m.kind != Message::Kind::kRequestPart) return;
  // it asks again while a part is claimed for it here: it never heard that
  // offer (lost on the way), so it hears it again
  for (PartIndex v : open_claims_) {
    ClaimRecord& c = claims_[v];
    if (c.assembler == to.index && c.deliverer == m.from && c.state == ClaimRecord::State::kOffered) {
      c.since = io_->now();
      io_->Send(to, Deliverer(m.from), {Message::Kind::kOffer, to.index, m.from, v});
      return;
    }
  }
  // Algorithm 4: answer from its own partition; the part it offers is
  // claimed for the asker (SPEC §6: nobody else may claim it)
  PartitionView& view = view_;  // kept between requests: no allocations
  view.parts.clear();
  view.masses.clear();
  {
    ScopedTimer timed(times_.ordering_s);
    for (int s : partition_->sites_of(to.index)) {
      for (int v : SiteParts(s)) {
        if (mass_.status(v) != PartStatus::kUnplaced) continue;
        view.parts.push_back(v);
        view.masses.push_back(mass_.Mass(v));
      }
    }
  }
  const Message reply = assembly_[to.index].Answer(m, view);
  if (reply.kind == Message::Kind::kOffer) {
    {
      ScopedTimer timed(times_.ordering_s);
      mass_.Claim(reply.part);
    }
    RecordClaim(reply.part, to.index, m.from);
    masses_changed_ = true;
  }
  io_->Send(to, Deliverer(m.from), reply);
}

// A lost assembly robot's sites go to its neighbours through the
// partitioning (hull vertex swap's dormant sites: the nearest robot that can
// take each in); no delivery robot asks it again.
void PaperTeam::OnRobotLost(RobotId robot) {
  if (robot.team != Team::kAssembly) return;
  partition_->Leave(robot.index);
  for (DeliveryAgent& d : choosers_) d.Forget(robot.index);
  masses_changed_ = true;
}

// A part for a lost assembly robot goes to another, chosen as Algorithm 3
// chooses (at random among those it knows).
int PaperTeam::Redirect(int j) { return choosers_[j].ChooseAssembler().value_or(-1); }

void PaperTeam::OnTick() {
  // a delivery robot that had no answer in time asks again (the request or
  // the answer was lost, or the robot it asked is)
  for (int j = 0; j < nd(); ++j) {
    DeliveryRobot& d = delivery_[j];
    if (d.next == Step::kAwaitReply && io_->now() >= d.reply_deadline && !Dead(Deliverer(j))) {
      d.next = Step::kDecide;
      DeliveryDecide(j);
    }
  }
  PartitionRound();
}

// An assembly robot's new position, relayed through the team to every
// delivery robot (README: messages).
void PaperTeam::Announce(int i) {
  for (int j = 0; j < nd(); ++j) io_->Relay(Assembler(i), Deliverer(j), {Message::Kind::kHello, i, j, -1});
}

// "placed v" to its neighbours (Alg. 4 line 12)
void PaperTeam::AfterPlacement(int i, PartIndex v) {
  io_->Broadcast(Assembler(i), Team::kDelivery, {Message::Kind::kPlaced, i, -1, v}, true);
}

// Algorithm 3 line 2: to a random assembly robot.
void PaperTeam::DeliveryDecide(int j) {
  DeliveryRobot& d = delivery_[j];
  const auto r = choosers_[j].ChooseAssembler();
  if (!r) {
    d.next = Step::kDecide;
    return io_->WakeAt(Deliverer(j), io_->now() + 1.0);
  }
  d.assembler = *r;
  const Eigen::Vector2d target = *choosers_[j].LastKnownPosition(*r);
  if (!StartDrive(j, target, MeetDistance(false), -1, Step::kAtAssembler, Step::kDecide)) Retreat(j, Step::kDecide);
}

// Algorithm 3 line 3: ask for the highest-mass unclaimed part of its
// partition. The answer comes in OnMessage (at once, or after the radio's
// delay), or not at all: the tick gives up on it at reply_deadline.
void PaperTeam::DeliveryAtAssembler(int j) {
  DeliveryRobot& d = delivery_[j];
  d.next = Step::kAwaitReply;
  d.reply_deadline = io_->now() + kReplyWait + 2.0 * latency_[j];
  if (!io_->Send(Deliverer(j), Assembler(d.assembler), {Message::Kind::kRequestPart, j, d.assembler, -1})) {
    // it moved away since we last heard from it: try again
    d.next = Step::kDecide;
    return io_->WakeAt(Deliverer(j), io_->now() + 0.5);
  }
}

void PaperTeam::Answered(int j, const Message& answer) {
  DeliveryRobot& d = delivery_[j];
  d.next = Step::kDecide;
  if (answer.kind != Message::Kind::kOffer) {
    CheckDeadlock();
    if (deadlocked_) return;
    return Retreat(j, Step::kDecide);  // wait by the depot, out of the way
  }
  d.part = answer.part;
  io_->NoteClaim(Deliverer(j), d.part);
  DeliveryToDepot(j);
}

TeamFigures PaperTeam::Figures(const RobotWorld& io) const {
  TeamFigures f;
  f.availability = mass_.PositiveMassCount();
  int holding = 0;
  for (int i = 0; i < na(); ++i) {
    double m = 0.0;
    bool has = false;
    for (int s : partition_->sites_of(i)) {
      for (int v : SiteParts(s)) {
        const auto phi = mass_.Mass(v);
        if (phi.is_positive()) has = true;
        m += phi.ToDouble();
      }
    }
    holding += has;
    f.robot_mass.push_back(m);
    f.partition_messages.push_back(partition_->messages_sent(i));
  }
  f.released_claims = released_claims_;
  f.throughput = std::min(holding, io.team_size(Team::kDelivery));
  return f;
}

// A part's mass in the partition: φ relative to 2^ref_log2_ (a recent
// largest φ, so that 2^-1000 scores do not all read 0 at once), and never 0
// for a part with φ > 0 (its site must have an owner to be delivered). The
// partition's choices do not depend on the scale (SPEC §5: ΔH's sign).
double PaperTeam::PartitionMass(double log2) const {  // of a part whose φ is 2^log2
  if (!std::isfinite(log2)) return 0.0;
  return std::max(std::exp2(log2 - ref_log2_), std::numeric_limits<double>::min());
}

// Σ PartitionMass over each site's parts, as (site, mass) for the sites
// whose parts' φ changed since the last call (DemandingMass::TakeChanges);
// every site, against a new reference, when every φ changed or a changed φ
// left 2^±900 of the reference. The list stands until the next call.
const std::vector<std::pair<int, double>>& PaperTeam::SiteMasses() {
  ScopedTimer ordering(times_.ordering_s);
  bool all = false;
  const std::vector<PartIndex>& changed = mass_.TakeChanges(&all);
  for (PartIndex v : changed) {
    const double log2 = mass_.Mass(v).log2();
    if (std::isfinite(log2) && std::abs(log2 - ref_log2_) > 900.0) all = true;
  }
  std::vector<std::pair<int, double>>& out = site_masses_;
  out.clear();
  if (all) {
    std::vector<double>& log2 = scratch_log2_;  // every φ, read once
    log2.resize(static_cast<std::size_t>(bp_.size()));
    double top = -std::numeric_limits<double>::infinity();
    for (PartIndex v = 0; v < bp_.size(); ++v) top = std::max(top, log2[v] = mass_.Mass(v).log2());
    ref_log2_ = std::isfinite(top) ? top : 0.0;
    std::vector<double> sums(site_count_, 0.0);
    for (PartIndex v = 0; v < bp_.size(); ++v) sums[site_of_[v]] += PartitionMass(log2[v]);
    for (std::size_t site = 0; site < site_count_; ++site) out.emplace_back(static_cast<int>(site), sums[site]);
    return out;
  }
  std::vector<int>& sites = scratch_sites_;
  sites.clear();
  for (PartIndex v : changed) sites.push_back(site_of_[v]);
  std::sort(sites.begin(), sites.end());
  sites.erase(std::unique(sites.begin(), sites.end()), sites.end());
  for (int site : sites) {
    double sum = 0.0;
    for (int v : SiteParts(site)) sum += PartitionMass(v);
    out.emplace_back(site, sum);
  }
  return out;
}

// the partition keeps rebalancing as the masses change (paper III)
void PaperTeam::PartitionRound() {
  if (mass_.remaining() > 0) io_->TickAt(io_->now() + kPartitionPeriod);
  if (!masses_changed_ && partition_->converged()) return;  // nothing new to balance
  masses_changed_ = false;
  const std::vector<std::pair<int, double>>& changes = SiteMasses();  // ordering's share
  ScopedTimer timed(times_.partition_s);
  for (const auto& [site, mass] : changes) {
    if (mass != partition_->sites()[site].mass) partition_->SetSiteMass(site, mass);
  }
  const auto before = PartitionMessages();
  for (int k = 0; k < kPartitionSteps && !partition_->converged(); ++k) partition_->Step();
  io_->CountMessages(PartitionMessages() - before);
}

std::int64_t PaperTeam::PartitionMessages() const {
  std::int64_t m = 0;
  for (int r = 0; r < partition_->robots(); ++r) m += partition_->messages_sent(r);
  return m;
}

}  // namespace

std::unique_ptr<Controller> MakePaperTeam(const models::World& world) { return std::make_unique<PaperTeam>(world); }

}  // namespace cobuild::controller
