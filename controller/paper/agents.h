#pragma once
// The paper's robots (Algorithms 3 and 4) as agents with private state. Each sees the world only through what it is given: its
// own perception and the messages addressed to it. The engine's event loop
// moves them and delivers their messages; tests drive them with fakes.

#include <Eigen/Core>
#include <cstdint>
#include <deque>
#include <optional>
#include <random>
#include <span>
#include <vector>

#include "controller/controller.h"
#include "controller/log_mass.h"
#include "models/blueprint.h"

namespace cobuild::controller {

using models::PartIndex;

/// What an assembly robot sees of its own partition when asked for a part:
/// its unclaimed parts and their demanding masses.
struct PartitionView {
  std::vector<PartIndex> parts;  ///< unplaced, unclaimed parts of its partition
  std::vector<LogMass> masses;   ///< φ of each
};

/// Algorithm 4 from the robot's side: answers part requests from its own
/// partition and keeps the parts handed to it until it can place them.
class AssemblyAgent {
 public:
  explicit AssemblyAgent(int id) : id_(id) {}
  int id() const { return id_; }

  /// The answer to a part request: the highest-mass part of its partition
  /// with positive mass (ties to the lower index), which the caller claims.
  Message Answer(const Message& request, const PartitionView& view) const;
  /// A part arrives (Alg. 4 line 11); it waits in a queue until placed.
  void Receive(PartIndex part) { held_.push_back(part); }
  /// The first held part that `placeable` accepts, removed from the queue;
  /// parts that cannot be placed yet wait (never a violation).
  template <class Placeable>
  std::optional<PartIndex> NextToPlace(Placeable&& placeable) {
    for (auto it = held_.begin(); it != held_.end(); ++it) {
      if (placeable(*it)) {
        const PartIndex v = *it;
        held_.erase(it);
        return v;
      }
    }
    return std::nullopt;
  }
  std::size_t held() const { return held_.size(); }
  /// The robot is lost: what it held is gone with it.
  void DropAll() { held_.clear(); }
  const std::deque<PartIndex>& held_parts() const { return held_; }

 private:
  int id_;
  std::deque<PartIndex> held_;
};

/// Algorithm 3: a delivery robot's private state and choices.
class DeliveryAgent {
 public:
  DeliveryAgent(int id, std::uint64_t seed) : id_(id), rng_(seed) {}
  int id() const { return id_; }

  /// Remembers the assembly robots it has heard of (hello messages) and where.
  void Hear(const Message& message);
  /// Algorithm 3 line 2: a random assembly robot among those it has heard of;
  /// none if it has heard of none.
  std::optional<int> ChooseAssembler();
  /// `assembler` is lost: it is never chosen again.
  void Forget(int assembler);
  /// Where it last heard `assembler` was.
  std::optional<Eigen::Vector2d> LastKnownPosition(int assembler) const;
  std::size_t known() const { return known_.size(); }

 private:
  struct Known {
    int id;
    Eigen::Vector2d position;
  };
  int id_;
  std::mt19937_64 rng_;
  std::vector<Known> known_;  // sorted by id
  std::vector<int> forgotten_;  // lost: never heard of again
};

}  // namespace cobuild::controller
