// The GLSL loader: include resolution, once-only inclusion, #line markers, and its errors.
#include "truelight/shading/glsl_source.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <map>
#include <vector>

namespace truelight::shading {
namespace {

namespace fs = std::filesystem;

class GlslSourceTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("truelight_glsl_source_" +
             std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(root_);
    fs::create_directories(root_ / "lib" / "sub");
  }
  void TearDown() override { fs::remove_all(root_); }

  fs::path write(const fs::path& relative, const std::string& text) {
    fs::path path = root_ / relative;
    std::ofstream(path) << text;
    return path;
  }

  GlslSource load(const fs::path& relative) {
    std::vector<fs::path> dirs = {root_ / "lib"};
    return loadGlslFile(root_ / relative, dirs);
  }

  std::string loadError(const fs::path& relative) {
    try {
      load(relative);
    } catch (const GlslSourceError& error) {
      return error.what();
    }
    return "(no error)";
  }

  fs::path root_;
};

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> result;
  size_t start = 0;
  while (start < text.size()) {
    size_t end = text.find('\n', start);
    result.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  return result;
}

TEST_F(GlslSourceTest, ResolvesIncludesWithLineMarkers) {
  write("lib/a.glsl", "#pragma once\nfloat a() { return 1.0f; }\n");
  write("main.frag", "#version 450\n// comment\n#include \"a.glsl\"\nvoid main() {}\n");
  GlslSource source = load("main.frag");
  std::vector<std::string> expected = {
      "#version 450", "#line 2 0",     "// comment", "#line 1 1", "", "float a() { return 1.0f; }",
      "#line 4 0",    "void main() {}"};
  EXPECT_EQ(lines(source.text), expected) << source.text;
  ASSERT_EQ(source.files.size(), 2u);
  EXPECT_EQ(source.files[0], root_ / "main.frag");
  EXPECT_EQ(source.files[1], root_ / "lib" / "a.glsl");
}

TEST_F(GlslSourceTest, RelativeToTheIncludingFileFirst) {
  write("lib/sub/b.glsl", "#include \"c.glsl\"\n");
  write("lib/sub/c.glsl", "float nearC;\n");
  write("lib/c.glsl", "float farC;\n");
  write("main.frag", "#version 450\n#include \"sub/b.glsl\"\n");
  GlslSource source = load("main.frag");
  EXPECT_NE(source.text.find("nearC"), std::string::npos);
  EXPECT_EQ(source.text.find("farC"), std::string::npos);
  EXPECT_EQ(source.location(2, 1), (root_ / "lib/sub/c.glsl").string() + ":1");
}

TEST_F(GlslSourceTest, EachFileOnce) {
  write("lib/a.glsl", "float a;\n");
  write("lib/b.glsl", "#include \"a.glsl\"\nfloat b;\n");
  write("main.frag",
        "#version 450\n#include \"a.glsl\"\n#include \"b.glsl\"\n#include \"a.glsl\"\n");
  GlslSource source = load("main.frag");
  EXPECT_EQ(source.text.find("float a;"), source.text.rfind("float a;"));
  EXPECT_EQ(source.files.size(), 3u);
}

TEST_F(GlslSourceTest, LineNumbersMatchTheFiles) {
  write("lib/a.glsl", "// one\n// two\nfloat marker;\n");
  write("main.frag", "#version 450\n\n#include \"a.glsl\"\nfloat after;\n");
  GlslSource source = load("main.frag");
  // Replay the markers: each line's (string, line) as the GLSL 4.50 rules assign it.
  int string = 0;
  int line = 1;
  std::map<std::string, std::pair<int, int>> where;
  for (const std::string& text : lines(source.text)) {
    if (text.rfind("#line ", 0) == 0) {
      std::sscanf(text.c_str(), "#line %d %d", &line, &string);
      continue;
    }
    where[text] = {string, line};
    ++line;
  }
  EXPECT_EQ(where["float marker;"], std::make_pair(1, 3));
  EXPECT_EQ(where["float after;"], std::make_pair(0, 4));
}

TEST_F(GlslSourceTest, MissingFileNamesTheIncludeLine) {
  write("main.frag", "#version 450\n\n#include \"nowhere.glsl\"\n");
  std::string error = loadError("main.frag");
  EXPECT_NE(error.find("main.frag:3: cannot find include \"nowhere.glsl\""), std::string::npos)
      << error;
  EXPECT_NE(loadError("absent.frag").find("absent.frag: cannot read"), std::string::npos);
}

TEST_F(GlslSourceTest, DetectsCycles) {
  write("lib/a.glsl", "#include \"b.glsl\"\n");
  write("lib/b.glsl", "\n#include \"a.glsl\"\n");
  write("main.frag", "#version 450\n#include \"a.glsl\"\n");
  std::string error = loadError("main.frag");
  EXPECT_NE(error.find("b.glsl:2: include cycle: main.frag -> a.glsl -> b.glsl -> a.glsl"),
            std::string::npos)
      << error;
}

TEST_F(GlslSourceTest, MalformedIncludes) {
  write("a.frag", "#version 450\n#include \"unterminated.glsl\n");
  EXPECT_NE(loadError("a.frag").find("a.frag:2: #include path is missing its closing quote"),
            std::string::npos);
  write("b.frag", "#version 450\n#include <angled.glsl>\n");
  EXPECT_NE(loadError("b.frag").find("b.frag:2: #include needs a quoted path"), std::string::npos);
}

TEST_F(GlslSourceTest, VersionRules) {
  write("late.frag", "float x;\n#version 450\n");
  EXPECT_NE(loadError("late.frag").find("late.frag:1: the shader must start with #version"),
            std::string::npos)
      << loadError("late.frag");
  write("lib/v.glsl", "#version 450\n");
  write("inc.frag", "#version 450\n#include \"v.glsl\"\n");
  EXPECT_NE(loadError("inc.frag").find("v.glsl:1: #version in an included file"),
            std::string::npos);
  write("commented.frag", "// header\n/* block\n#include \"x\" */\n#version 450\n");
  EXPECT_NO_THROW(load("commented.frag"));
}

TEST_F(GlslSourceTest, IncludesInCommentsAreIgnored) {
  write("main.frag", "#version 450\n/*\n#include \"none.glsl\"\n*/\n// #include \"none.glsl\"\n");
  EXPECT_NO_THROW(load("main.frag"));
}

TEST_F(GlslSourceTest, MapsDriverLogsBackToFiles) {
  write("lib/a.glsl", "float a;\n");
  write("main.frag", "#version 450\n#include \"a.glsl\"\n");
  GlslSource source = load("main.frag");
  std::string a = (root_ / "lib/a.glsl").string();
  EXPECT_EQ(source.mapDriverLog("1:7(12): error: bad\n"), a + ":7: error: bad\n");
  EXPECT_EQ(source.mapDriverLog("1(7) : error C0000: bad"), a + ":7 : error C0000: bad\n");
  EXPECT_EQ(source.mapDriverLog("ERROR: 1:7: bad"), "ERROR: " + a + ":7: bad\n");
  EXPECT_EQ(source.mapDriverLog("9:1(1): odd"), "string 9:1: odd\n");
  EXPECT_EQ(source.mapDriverLog("no location"), "no location\n");
}

TEST(ShadingGlsl, TheSharedFilesLoad) {
  std::vector<fs::path> dirs = {shadingGlslDir()};
  GlslSource source = preprocessGlsl("#version 450\n#include \"truelight/shading/lighting.glsl\"\n",
                                     "inline.frag", dirs);
  ASSERT_EQ(source.files.size(), 4u);  // inline, lighting, prelude, uniforms
  EXPECT_EQ(source.files[1].filename(), "lighting.glsl");
  EXPECT_NE(source.text.find("shadeFragment"), std::string::npos);
  EXPECT_EQ(source.text.find("#pragma once"), std::string::npos);
}

}  // namespace
}  // namespace truelight::shading
