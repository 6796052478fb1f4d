#include "truelight/files/strict_json.hpp"

#include <string>

#include <gtest/gtest.h>

namespace truelight::files {
namespace {

std::string errorOf(const std::string& text) {
  try {
    parseStrictJson(text, "suite.json");
  } catch (const InputFileError& e) {
    return e.what();
  }
  return "no error";
}

TEST(StrictJson, ParsesOrdinaryJson) {
  const nlohmann::json j = parseStrictJson(R"({"a": [1, {"b": "c"}], "d": null})", "f");
  EXPECT_EQ(j["a"][1]["b"], "c");
}

TEST(StrictJson, DuplicateKeysAreRefusedWhereTheyAre) {
  EXPECT_EQ(errorOf(R"({"views": [{"scene": "a", "scene": "b"}]})"),
            "suite.json: /views/0/scene: duplicate key \"scene\" (JSON keeps only one: remove or "
            "rename one)");
  EXPECT_EQ(errorOf(R"({"a/b~": 1, "a/b~": 2})"),
            "suite.json: /a~1b~0: duplicate key \"a/b~\" (JSON keeps only one: remove or rename "
            "one)");
}

TEST(StrictJson, SyntaxErrorsHaveALineAndAColumn) {
  EXPECT_EQ(errorOf("{\n  \"a\": [1,\n  }").substr(0, 20), "suite.json:3:3: /a/1");
  EXPECT_NE(errorOf("{} trailing").find("suite.json:1:6: /: syntax error"), std::string::npos)
      << errorOf("{} trailing");
  EXPECT_NE(errorOf("").find("suite.json:1:"), std::string::npos);
}

TEST(StrictJson, DeepNestingIsRefused) {
  const std::string deep = std::string(100, '[') + std::string(100, ']');
  EXPECT_NE(errorOf(deep).find("nested deeper than 64 levels"), std::string::npos);
  const std::string ok = std::string(60, '[') + std::string(60, ']');
  EXPECT_EQ(errorOf(ok), "no error");
}

TEST(StrictJson, UnknownKeysAreNamedWithTheNearestAllowedOne) {
  const auto problem = [](const std::string& text) {
    try {
      refuseUnknownKeys(parseStrictJson(text, "s.json")["views"][0], "/views/0",
                        {"scene", "variants", "cameras"}, "s.json");
    } catch (const InputFileError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(problem(R"({"views": [{"scene": "a", "camera": ["x"]}]})"),
            "s.json: /views/0/camera: unknown key \"camera\" (did you mean \"cameras\"?); "
            "allowed: scene, variants, cameras");
  EXPECT_NE(problem(R"({"views": [{"Scene": "a"}]})").find("did you mean \"scene\""),
            std::string::npos);
  EXPECT_EQ(problem(R"({"views": [{"colour": 1}]})"),
            "s.json: /views/0/colour: unknown key \"colour\"; allowed: scene, variants, cameras");
  EXPECT_EQ(problem(R"({"views": [{"scene": "a"}]})"), "no error");
  EXPECT_EQ(problem(R"({"views": [[]]})"), "s.json: /views/0: expected an object");
}

}  // namespace
}  // namespace truelight::files
