#include "models/json_writer.h"

#include <gtest/gtest.h>

namespace cobuild::models {
namespace {

TEST(JsonWriter, WritesNestedDocument) {
  JsonWriter json;
  json.BeginObject().Key("a").Integer(1).Key("b").BeginArray().String("x\"y").Number(0.5).Bool(false).EndArray();
  json.Key("c").Null().EndObject();
  EXPECT_EQ(json.str(), R"({"a":1,"b":["x\"y",0.5,false],"c":null})");
}

}  // namespace
}  // namespace cobuild::models
