// UTF-8 validation and sanitising (common/utf8.h) on hand-made bytes.
#include "common/utf8.h"

#include <gtest/gtest.h>

namespace povbench {
namespace {

TEST(Utf8, ValidatesByRfc3629) {
  EXPECT_TRUE(IsValidUtf8(""));
  EXPECT_TRUE(IsValidUtf8("plain ascii"));
  EXPECT_TRUE(IsValidUtf8("\xC3\xA9"));           // é, 2 bytes.
  EXPECT_TRUE(IsValidUtf8("\xE2\x82\xAC"));       // €, 3 bytes.
  EXPECT_TRUE(IsValidUtf8("\xF0\x9F\x98\x80"));   // U+1F600, 4 bytes.
  EXPECT_FALSE(IsValidUtf8("\xC0\xAF"));          // Overlong '/'.
  EXPECT_FALSE(IsValidUtf8("\xE0\x80\xAF"));      // Overlong, 3 bytes.
  EXPECT_FALSE(IsValidUtf8("\xED\xA0\x80"));      // A surrogate, U+D800.
  EXPECT_FALSE(IsValidUtf8("\xF4\x90\x80\x80"));  // Above U+10FFFF.
  EXPECT_FALSE(IsValidUtf8("\xC3"));              // Cut short.
  EXPECT_FALSE(IsValidUtf8("\x80"));              // A lone continuation.
  EXPECT_FALSE(IsValidUtf8("\xFF"));
}

TEST(Utf8, SanitisingReplacesWhatCannotBePrinted) {
  const std::string r = "\xEF\xBF\xBD";  // U+FFFD.
  EXPECT_EQ(SanitizedUtf8("ok \xC3\xA9\ttab\nline"), "ok \xC3\xA9\ttab\nline");
  EXPECT_EQ(SanitizedUtf8("a\xFF"
                          "b"),
            "a" + r + "b");
  EXPECT_EQ(SanitizedUtf8("\xC3"), r);
  EXPECT_EQ(SanitizedUtf8("bell\x07"), "bell" + r);
  EXPECT_EQ(SanitizedUtf8("del\x7F"), "del" + r);
  EXPECT_TRUE(IsValidUtf8(SanitizedUtf8("\xED\xA0\x80\xF4\x90\x80\x80")));
}

}  // namespace
}  // namespace povbench
