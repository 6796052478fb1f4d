#include "truelight/files/safe_text.hpp"

#include <string>

#include <gtest/gtest.h>

namespace truelight::files {
namespace {

TEST(SafeText, InvalidUtf8BecomesTheReplacementCharacter) {
  EXPECT_EQ(validUtf8("plain \xc3\xa9"), "plain \xc3\xa9");
  EXPECT_EQ(validUtf8("\xff"), "\xef\xbf\xbd");
  EXPECT_EQ(validUtf8("\xc0\xaf"), "\xef\xbf\xbd\xef\xbf\xbd");                  // overlong '/'
  EXPECT_EQ(validUtf8("\xed\xa0\x80"), "\xef\xbf\xbd\xef\xbf\xbd\xef\xbf\xbd");  // surrogate
  EXPECT_EQ(validUtf8("\xe2\x82"), "\xef\xbf\xbd\xef\xbf\xbd");                  // cut short
}

TEST(SafeText, MarkupEscapesEverythingXmlForbidsOrMisreads) {
  EXPECT_EQ(escapeMarkup("<a href=\"x\">&'</a>"),
            "&lt;a href=&quot;x&quot;&gt;&amp;&#39;&lt;/a&gt;");
  EXPECT_EQ(escapeMarkup(std::string("nul\0bell\x07", 9)),
            "nul\xef\xbf\xbd"
            "bell\xef\xbf\xbd");
  EXPECT_EQ(escapeMarkup("a\tb\nc\rd"), "a&#9;b&#10;c&#13;d");
  EXPECT_EQ(escapeMarkup("\xef\xbf\xbf"), "\xef\xbf\xbd");  // U+FFFF
  EXPECT_EQ(escapeMarkup("\xff"), "\xef\xbf\xbd");
}

TEST(SafeText, TerminalTextHasNoControlCharacters) {
  EXPECT_EQ(forTerminal("out/street-default-front-rt.exr"), "out/street-default-front-rt.exr");
  EXPECT_EQ(forTerminal("\x1b[2J\x7f"), "\\x1b[2J\\x7f");
  EXPECT_EQ(forTerminal("\xc2\x9b"
                        "31m"),
            "\\xc2\\x9b"
            "31m");  // C1 CSI
  EXPECT_EQ(forTerminal("caf\xc3\xa9"), "caf\xc3\xa9");
  EXPECT_EQ(forTerminal("\xff"), "\\xff");
}

}  // namespace
}  // namespace truelight::files
