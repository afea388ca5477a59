#include "controller/paper/agents.h"

#include <algorithm>

namespace cobuild::controller {

Message AssemblyAgent::Answer(const Message& request, const PartitionView& view) const {
  Message reply;
  reply.from = id_;
  reply.to = request.from;
  reply.kind = Message::Kind::kNothing;
  LogMass best;
  for (std::size_t k = 0; k < view.parts.size(); ++k) {
    if (view.masses[k].is_zero()) continue;
    if (reply.part < 0 || view.masses[k] > best || (view.masses[k] == best && view.parts[k] < reply.part)) {
      reply.part = view.parts[k];
      best = view.masses[k];
    }
  }
  if (reply.part >= 0) reply.kind = Message::Kind::kOffer;
  return reply;
}

void DeliveryAgent::Hear(const Message& message) {
  if (message.kind != Message::Kind::kHello && message.kind != Message::Kind::kPlaced) return;
  if (std::find(forgotten_.begin(), forgotten_.end(), message.from) != forgotten_.end()) return;  // a late message
  auto it = std::lower_bound(known_.begin(), known_.end(), message.from,
                             [](const Known& k, int id) { return k.id < id; });
  if (it != known_.end() && it->id == message.from) {
    it->position = message.position;
  } else {
    known_.insert(it, {message.from, message.position});
  }
}

std::optional<int> DeliveryAgent::ChooseAssembler() {
  if (known_.empty()) return std::nullopt;
  return known_[rng_() % known_.size()].id;
}

void DeliveryAgent::Forget(int assembler) {
  forgotten_.push_back(assembler);
  std::erase_if(known_, [&](const Known& k) { return k.id == assembler; });
}

std::optional<Eigen::Vector2d> DeliveryAgent::LastKnownPosition(int assembler) const {
  for (const Known& k : known_) {
    if (k.id == assembler) return k.position;
  }
  return std::nullopt;
}

}  // namespace cobuild::controller
