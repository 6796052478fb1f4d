#include "truelight/files/safe_names.hpp"

#include <cctype>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace truelight::files {
namespace {

TEST(Slug, KeepsPlainNames) {
  for (const char* name : {"street", "cel_bands", "spot-falloff", "v2.1", "A_b-C.9"}) {
    EXPECT_EQ(slug(name), name);
    EXPECT_TRUE(isSlug(name));
  }
}

TEST(Slug, HostileNamesBecomeOneSafeComponent) {
  const std::vector<std::string> hostile = {"/tmp/abs",
                                            "../../escaped",
                                            "..",
                                            ".",
                                            "",
                                            ".hidden",
                                            "-rf",
                                            std::string("cut\0here", 8),
                                            "tab\there\nnew\rline\x1b[31m",
                                            "<script>alert(1)</script>",
                                            "rue \xc3\xa9"
                                            "clair\xc3\xa9"
                                            "e",
                                            "\xff\xfe"
                                            " invalid utf-8",
                                            std::string(300, 'x'),
                                            std::string(300, '/'),
                                            "a\\b:c*d?e\"f<g>h|i"};
  for (const std::string& name : hostile) {
    const std::string s = slug(name);
    SCOPED_TRACE(name);
    EXPECT_FALSE(s.empty());
    EXPECT_NE(s, ".");
    EXPECT_NE(s, "..");
    EXPECT_LE(s.size(), kMaxSlugBytes);
    EXPECT_NE(s.front(), '.');
    EXPECT_NE(s.front(), '-');
    for (const char c : s) {
      EXPECT_TRUE(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.')
          << "byte " << static_cast<int>(static_cast<unsigned char>(c)) << " in " << s;
    }
    EXPECT_TRUE(isSlug(s)) << s << " is not its own slug";
  }
  EXPECT_EQ(slug("/tmp/abs").substr(0, 9), "_tmp_abs-");
  EXPECT_EQ(slug(""), "_-811c9dc5");
}

TEST(Slug, NamesThatDifferKeepDifferentSlugs) {
  EXPECT_NE(slug("a/b"), slug("a_b"));
  EXPECT_NE(slug("a/b"), slug("a:b"));
  EXPECT_NE(slug(std::string(300, 'x')), slug(std::string(301, 'x')));
  EXPECT_NE(slug(std::string("a\0b", 3)), slug("a"));
  EXPECT_EQ(slug("a/b"), slug("a/b"));  // the same every run
}

TEST(Slug, SafeStemsAreSlugsJoined) {
  EXPECT_TRUE(isSafeStem(slug(std::string(300, 'x')) + "-" + slug("/a") + "-" + slug("..")));
  EXPECT_TRUE(isSafeStem("street-default-front-2"));
  for (const char* bad : {"", ".x", "-x", "a/b", "a b", "a\x01"})
    EXPECT_FALSE(isSafeStem(bad)) << bad;
  EXPECT_FALSE(isSafeStem(std::string(kMaxStemBytes + 1, 'x')));
}

TEST(UniqueStems, TheSecondClaimGetsASuffix) {
  UniqueStems stems;
  EXPECT_EQ(stems.claim("view"), "view");
  EXPECT_EQ(stems.claim("view"), "view-2");
  EXPECT_EQ(stems.claim("View"), "View-3") << "a case-insensitive file system would merge them";
  EXPECT_EQ(stems.claim("view-2"), "view-2-2");
  EXPECT_EQ(stems.claim("other"), "other");
}

}  // namespace
}  // namespace truelight::files
