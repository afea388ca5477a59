#pragma once
// Checks of a construction run that several tests share.

#include <gtest/gtest.h>

#include <map>
#include <regex>
#include <string>

#include "controller/demanding_mass.h"
#include "engine/report.h"
#include "models/world.h"

namespace cobuild::engine {

// Every placement after its Gp parents, and no placement leaves a part
// without an access chain (replayed on a fresh ordering state).
inline void ExpectOrderObeysTheRules(const models::World& world, const RunReport& r) {
  const models::Blueprint& bp = *world.blueprint;
  controller::DemandingMass mass(bp, {});
  std::map<std::string, double> placed_at;
  for (const auto& p : r.placements) {
    const auto v = bp.Find(p.part);
    ASSERT_TRUE(v.has_value());
    ASSERT_EQ(placed_at.count(p.part), 0u) << p.part << " placed twice";
    for (models::PartIndex u : bp.GpParents(*v)) {
      ASSERT_TRUE(placed_at.count(bp.part(u).id)) << p.part << " before its parent " << bp.part(u).id;
    }
    placed_at[p.part] = p.t;
    mass.Place(*v);
    for (models::PartIndex u = 0; u < bp.size(); ++u) {
      if (mass.status(u) == controller::PartStatus::kUnplaced) {
        ASSERT_NE(mass.dist(u), controller::kUnreachable) << "placing " << p.part << " shut in " << bp.part(u).id;
      }
    }
  }
}

// The report without what differs between two runs of one build: wall times.
inline std::string WithoutWallTimes(std::string json) {
  json = std::regex_replace(json, std::regex("\"wall_s\":[^,}]*"), "");
  return std::regex_replace(json, std::regex("\"wall_shares_s\":\\{[^}]*\\}"), "");
}

}  // namespace cobuild::engine
