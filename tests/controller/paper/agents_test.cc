// The paper's agents, driven with fakes of their perception.
#include "controller/paper/agents.h"

#include <gtest/gtest.h>

#include <map>

namespace cobuild::controller {
namespace {

TEST(Agents, DeliveryRobotChoosesOnlyAmongRobotsItHeardOf) {
  DeliveryAgent agent(0, 42);
  EXPECT_FALSE(agent.ChooseAssembler().has_value());  // heard of nobody: no global roster to peek at
  Message hello;
  hello.kind = Message::Kind::kHello;
  hello.from = 7;
  hello.position = {1, 2};
  agent.Hear(hello);
  for (int k = 0; k < 20; ++k) EXPECT_EQ(agent.ChooseAssembler(), 7);
  hello.from = 3;
  agent.Hear(hello);
  std::map<int, int> picks;
  for (int k = 0; k < 200; ++k) ++picks[*agent.ChooseAssembler()];
  EXPECT_EQ(picks.size(), 2u);
  EXPECT_GT(picks[3], 50);
  EXPECT_GT(picks[7], 50);
  EXPECT_EQ(*agent.LastKnownPosition(7), Eigen::Vector2d(1, 2));
}

TEST(Agents, AssemblyRobotOffersItsHighestMassPartAndWaitsForPlaceable) {
  AssemblyAgent agent(2);
  Message request;
  request.kind = Message::Kind::kRequestPart;
  request.from = 5;
  PartitionView view{{10, 11, 12},
                                 {LogMass::FromValue(0.25), LogMass::FromValue(0.75),
                                  LogMass()}};
  const Message offer = agent.Answer(request, view);
  EXPECT_EQ(offer.kind, Message::Kind::kOffer);
  EXPECT_EQ(offer.part, 11);
  EXPECT_EQ(offer.to, 5);
  const Message none = agent.Answer(request, {{12}, {LogMass()}});
  EXPECT_EQ(none.kind, Message::Kind::kNothing);
  agent.Receive(11);
  agent.Receive(10);
  EXPECT_EQ(agent.NextToPlace([](models::PartIndex v) { return v == 10; }), 10);  // 11 waits
  EXPECT_EQ(agent.held(), 1u);
  EXPECT_FALSE(agent.NextToPlace([](models::PartIndex) { return false; }).has_value());
}

}  // namespace
}  // namespace cobuild::controller
